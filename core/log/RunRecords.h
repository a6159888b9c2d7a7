#pragma once

#include "engine/FlightState.h"

#include <QByteArray>
#include <QDateTime>
#include <QString>

#include <array>
#include <cstdint>
#include <optional>
#include <span>

namespace swarm::log {

using engine::FlightState;

/// The code samples.flight_state stores for a state. The codes are part of the file format
/// (docs/run-store.md, "flight_states"): existing stores must read the same, so a code is never
/// reused or renumbered, and a new state gets a new code in a migration (core/log/Schema.cpp).
/// They differ from the engine enum's declaration order, which the engine may change freely.
int flightStateCode(FlightState state);
/// The state a stored code stands for; none for a code this build does not know.
std::optional<FlightState> flightStateFromCode(std::int64_t code);
/// Name in flight_states.name for a state (e.g. "formation" for InFormation).
const char *flightStateName(FlightState state);
/// Every state, in the order of its stored code (0, 1, 2, ...).
std::span<const FlightState> flightStatesByCode();

enum class RunStatus { Running, Finished, Aborted };
const char *runStatusName(RunStatus status);
std::optional<RunStatus> runStatusFromName(const QString &name);

/// What startRun() stores in the runs table.
struct RunInfo
{
    QDateTime startedAt; ///< UTC; invalid means "now"
    QString missionName;
    QString missionJson;
    QString controller;
    QString parametersJson;
    QString softwareVersion;
};

struct DroneInfo
{
    int index = 0; ///< 0-based drone index used by every other table
    QString name;
    QString uri;             ///< radio URI, e.g. radio://0/80/2M/E7E7E7E701
    int rigidBodyId = -1;    ///< mocap rigid body id, -1 if none
};

/// A run as listed by RunReader.
struct RunSummary
{
    qint64 id = 0;
    RunInfo info;
    RunStatus status = RunStatus::Running;
    QDateTime endedAt; ///< invalid while running or if unknown
};

/// One drone at one control tick. SI units except the commands, which are stored exactly as sent
/// over CRTP (commander setpoint: roll/pitch in degrees, yaw rate in deg/s, thrust 0..65535).
/// A value not known is NaN: stored as NULL, read back as NaN (RunReader).
struct SampleRecord
{
    int drone = 0;
    double t = 0.0; ///< s since run start
    std::array<double, 3> position{};          ///< m, world frame z up
    std::array<double, 3> velocity{};          ///< m/s
    double yaw = 0.0;                          ///< rad
    std::array<double, 3> referencePosition{}; ///< m
    std::array<double, 3> referenceVelocity{}; ///< m/s
    double rollDeg = 0.0;
    double pitchDeg = 0.0;
    double yawRateDegPerS = 0.0;
    std::uint16_t thrust = 0;
    FlightState flightState = FlightState::Idle;
    /// False when the store holds no known state (NULL, or a code of a newer build): then
    /// flightState is meaningless. The writer stores NULL for false.
    bool flightStateKnown = true;
};

/// One control tick of the engine loop; a value not known is NaN (NULL in the store).
struct TimingRecord
{
    qint64 tick = 0;
    double t = 0.0;            ///< s since run start
    double loopPeriodS = 0.0;  ///< measured period since the previous tick, s
    double controllerS = 0.0;  ///< controller step wall time, s
    double latencyS = 0.0;     ///< mocap frame age when the setpoints left, s
    double residual = 0.0;     ///< solver optimality residual (C/GMRES ||F||), dimensionless
    QString status;            ///< solver status, e.g. "ok"; pass QStringLiteral (no allocation)
    /// State shares the drones sent to their neighbours this tick (the decentralized MPC; 0 for a
    /// controller that shares nothing) and how many of them were lost (schema v5). RunReader
    /// reads a NULL (a row written before v5) as -1: not recorded.
    int shareMessages = 0;
    int sharesLost = 0;
};

struct EventRecord
{
    double t = 0.0;               ///< s since run start
    std::optional<int> drone;     ///< none for swarm-wide events
    QString kind;                 ///< dotted category, e.g. "safety.geofence", "log.dropped"
    QString message;

    /// Something went wrong in flight, or an operator had to stop it: a safety rule or watchdog
    /// ("safety.*"), an emergency stop or stop, a supervisor lock, tumble, crash or refused arm,
    /// a stall of the control loop. The run summary counts these and the report lists every one
    /// (docs/run-store.md, "Events").
    bool isSafety() const;
    /// A change of the firmware supervisor's state ("supervisor.*"); the report lists all of them.
    bool isSupervisor() const { return kind.startsWith(QLatin1String("supervisor.")); }
};

/// Onboard telemetry of one drone, as the log subsystem and the radio report it (schema v2).
struct TelemetryRecord
{
    int drone = 0;
    double t = 0.0;              ///< s since run start
    double batteryVoltage = 0.0; ///< V, pm.vbat; NaN when not known yet
    double linkQuality = 0.0;    ///< %, acked share of recent packets (LinkStatistics)
    int supervisorState = -1;    ///< supervisor.info, the whole 16-bit field; -1 when not known
    int supervisorKnown = 0;     ///< the bits of supervisorState the drone reported (schema v4)
};

enum class PacketDirection { Up, Down }; ///< up = PC to drone, down = drone to PC (acks)

/// Raw radio packet bytes; fixed storage so recording does not allocate. A Crazyradio payload is
/// at most 32 bytes (crazyradio-firmware usb_radio_protocol.md); longer input is truncated.
struct RadioPacketRecord
{
    static constexpr std::size_t maxBytes = 64;
    double t = 0.0;
    int drone = 0;
    PacketDirection direction = PacketDirection::Up;
    std::uint8_t size = 0;
    std::array<std::uint8_t, maxBytes> bytes{};

    QByteArray toByteArray() const
    {
        return QByteArray(reinterpret_cast<const char *>(bytes.data()), size);
    }
    static RadioPacketRecord make(double t, int drone, PacketDirection direction, const void *data,
                                  std::size_t size);
};

} // namespace swarm::log
