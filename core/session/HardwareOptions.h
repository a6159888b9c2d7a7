#pragma once

#include "engine/SafetySettings.h"
#include "mocap/NatNetSettings.h"
#include "radio/CrazyradioLink.h"
#include "session/TakeOffGate.h"

#include <QString>

#include <chrono>
#include <memory>
#include <optional>

namespace swarm::session {

/// How a HardwareSession reaches the swarm: the Crazyradios, the Motive server, the run store.
struct HardwareOptions
{
    QString databasePath;                   ///< run store file; empty: nothing is recorded
    mocap::NatNetSettings mocap;            ///< the Motive server (docs/mocap.md)
    radio::CrazyradioLinkSettings radio;    ///< dongle power, ARC, queues, timeouts (docs/radio.md)
    /// Tests only: opens emulated dongles. Empty: the real Crazyradios through libusb.
    radio::CrazyradioLink::TransportFactory transports;
    std::optional<engine::SafetySettings> safety; ///< overrides the mission's safety rules
    bool recordPackets = true;
    /// The operator authorises the take-off through this gate (MissionScript); none: the script
    /// takes off every drone by itself.
    std::shared_ptr<TakeOffGate> takeOffGate;
    /// How long finish() and the destructor wait for the radio threads (the NatNet client waits
    /// mocap.stopTimeout, the engine thread 2 s).
    std::chrono::milliseconds radioStopTimeout{1000};
};

} // namespace swarm::session
