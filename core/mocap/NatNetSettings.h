#pragma once

// How to reach a Motive server (docs/mocap.md, Configuring Motive).

#include "util/Result.h"

#include <QString>

#include <chrono>
#include <cstdint>

namespace swarm::mocap {

enum class NatNetTransport { Multicast, Unicast };

struct NatNetSettings
{
    QString serverAddress = QStringLiteral("127.0.0.1"); ///< IPv4 address or host name of the Motive PC
    /// IPv4 address of this machine's NIC on the mocap network; empty = let the kernel choose
    /// (a trap on multi-homed hosts: IMRCLab/motion_capture_tracking#11).
    QString localAddress;
    std::uint16_t commandPort = 1510; ///< the server's command port (NatNetTypes.h default)
    /// The data port: multicast frames arrive on it; in unicast frames arrive on the command
    /// socket (PacketClient.cpp) and this port is bound too when non-zero (some servers send there). 0 in
    /// unicast = do not bind a data socket (tests use it to stay on ephemeral ports).
    std::uint16_t dataPort = 1511;
    QString multicastGroup = QStringLiteral("239.255.42.99");
    NatNetTransport transport = NatNetTransport::Multicast;
    std::chrono::milliseconds serverInfoTimeout{2000}; ///< how long start() waits for NAT_SERVERINFO
    std::chrono::milliseconds keepAliveInterval{1000}; ///< unicast keep-alives (SDK: at least every 2 s)
    std::chrono::milliseconds stopTimeout{1000}; ///< how long stop() waits for the receive thread

    /// Empty when usable; else an error naming the setting and what was expected.
    Status validate() const;
};

} // namespace swarm::mocap
