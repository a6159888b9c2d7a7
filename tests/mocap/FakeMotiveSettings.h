#pragma once

// How a client reaches a FakeMotiveServer: unicast on loopback, frames on the command socket
// (dataPort 0: no fixed port, so parallel ctest runs never collide).

#include "FakeMotiveServer.h"

#include "mocap/NatNetSettings.h"

#include <chrono>

namespace swarm::mocap::test {

inline NatNetSettings unicastSettingsFor(const FakeMotiveServer &server, std::chrono::milliseconds serverInfoTimeout)
{
    NatNetSettings s;
    s.serverAddress = QStringLiteral("127.0.0.1");
    s.localAddress = QStringLiteral("127.0.0.1");
    s.commandPort = server.commandPort();
    s.dataPort = 0;
    s.transport = NatNetTransport::Unicast;
    s.serverInfoTimeout = serverInfoTimeout;
    return s;
}

} // namespace swarm::mocap::test
