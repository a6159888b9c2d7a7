#include "log/RunRecords.h"

#include <algorithm>
#include <cstring>

namespace swarm::log {

const char *flightStateName(FlightState state)
{
    switch (state) {
    case FlightState::Idle: return "idle";
    case FlightState::Ready: return "ready";
    case FlightState::TakingOff: return "taking_off";
    case FlightState::Hovering: return "hovering";
    case FlightState::Formation: return "formation";
    case FlightState::Landing: return "landing";
    case FlightState::Landed: return "landed";
    case FlightState::Emergency: return "emergency";
    case FlightState::Connecting: return "connecting";
    case FlightState::Lost: return "lost";
    case FlightState::Crashed: return "crashed";
    }
    return "unknown";
}

bool EventRecord::isSafety() const
{
    static const QLatin1String kinds[] = {QLatin1String("command.emergency_stop"), QLatin1String("command.stop"),
        QLatin1String("supervisor.locked"), QLatin1String("supervisor.tumbled"), QLatin1String("supervisor.crashed"),
        QLatin1String("supervisor.arming_refused"), QLatin1String("engine.loop_stall")};
    if (kind.startsWith(QLatin1String("safety.")))
        return true;
    for (QLatin1String k : kinds) {
        if (kind == k)
            return true;
    }
    return false;
}

const char *runStatusName(RunStatus status)
{
    switch (status) {
    case RunStatus::Running: return "running";
    case RunStatus::Finished: return "finished";
    case RunStatus::Aborted: return "aborted";
    }
    return "unknown";
}

std::optional<RunStatus> runStatusFromName(const QString &name)
{
    for (RunStatus status : {RunStatus::Running, RunStatus::Finished, RunStatus::Aborted}) {
        if (name == QLatin1String(runStatusName(status)))
            return status;
    }
    return std::nullopt;
}

RadioPacketRecord RadioPacketRecord::make(double t, int drone, PacketDirection direction, const void *data,
                                          std::size_t size)
{
    RadioPacketRecord packet;
    packet.t = t;
    packet.drone = drone;
    packet.direction = direction;
    const std::size_t kept = std::min(size, maxBytes);
    packet.size = static_cast<std::uint8_t>(kept);
    if (kept > 0)
        std::memcpy(packet.bytes.data(), data, kept);
    return packet;
}

} // namespace swarm::log
