#include "log/RunRecords.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace swarm::log {

namespace {

struct StoredFlightState
{
    FlightState state;
    const char *name;
};

// Indexed by stored code. Codes 0-7 came with schema v1 (1 was "armed"), 8 and 9 with v2, 10 with
// v3; the flight_states rows of core/log/Schema.cpp hold the same names (tests/log/tst_runschema).
constexpr std::array<StoredFlightState, 11> storedFlightStates{{
    {FlightState::Idle, "idle"},
    {FlightState::Ready, "ready"},
    {FlightState::TakingOff, "taking_off"},
    {FlightState::Hovering, "hovering"},
    {FlightState::InFormation, "formation"},
    {FlightState::Landing, "landing"},
    {FlightState::Landed, "landed"},
    {FlightState::Emergency, "emergency"},
    {FlightState::Connecting, "connecting"},
    {FlightState::Lost, "lost"},
    {FlightState::Crashed, "crashed"},
}};

constexpr std::array<FlightState, storedFlightStates.size()> statesByCode = [] {
    std::array<FlightState, storedFlightStates.size()> states{};
    for (std::size_t code = 0; code < storedFlightStates.size(); ++code)
        states[code] = storedFlightStates[code].state;
    return states;
}();

} // namespace

int flightStateCode(FlightState state)
{
    for (std::size_t code = 0; code < storedFlightStates.size(); ++code) {
        if (storedFlightStates[code].state == state)
            return static_cast<int>(code);
    }
    return -1; // unreachable: every enumerator has a row (tests/log/tst_runschema)
}

std::optional<FlightState> flightStateFromCode(std::int64_t code)
{
    if (code < 0 || code >= static_cast<std::int64_t>(storedFlightStates.size()))
        return std::nullopt;
    return storedFlightStates[static_cast<std::size_t>(code)].state;
}

const char *flightStateName(FlightState state)
{
    const int code = flightStateCode(state);
    return code < 0 ? "unknown" : storedFlightStates[static_cast<std::size_t>(code)].name;
}

std::span<const FlightState> flightStatesByCode()
{
    return statesByCode;
}

bool EventRecord::isSafety() const
{
    static const QLatin1String kinds[] = {
        QLatin1String("command.emergency_stop"), QLatin1String("command.stop"),
        QLatin1String("supervisor.locked"),      QLatin1String("supervisor.tumbled"),
        QLatin1String("supervisor.crashed"),     QLatin1String("supervisor.arming_refused"),
        QLatin1String("engine.loop_stall"),      QLatin1String("engine.transition_refused")};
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
