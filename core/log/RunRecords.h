#pragma once

#include <QByteArray>
#include <QDateTime>
#include <QString>

#include <array>
#include <cstdint>
#include <optional>

namespace swarm::log {

/// Flight state as stored in samples.flight_state; the table flight_states maps the code to its
/// name, so the codes below are part of the file format (docs/run-store.md). Never renumber.
enum class FlightState : int {
    Idle = 0,
    Ready = 1, ///< connected, telemetry streaming, on the ground (was "armed" in schema v1)
    TakingOff = 2,
    Hovering = 3,
    Formation = 4,
    Landing = 5,
    Landed = 6,
    Emergency = 7,
    Connecting = 8, ///< schema v2
    Lost = 9,       ///< schema v2: no mocap or no radio beyond the supervisor's timeout
    Crashed = 10,   ///< schema v3: came down without a controlled landing
};

/// Name written to flight_states.name for a code.
const char *flightStateName(FlightState state);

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
};

/// One control tick of the engine loop.
struct TimingRecord
{
    qint64 tick = 0;
    double t = 0.0;            ///< s since run start
    double loopPeriodS = 0.0;  ///< measured period since the previous tick, s
    double controllerS = 0.0;  ///< controller step wall time, s
    double latencyS = 0.0;     ///< mocap frame age when the setpoints left, s
    double residual = 0.0;     ///< solver optimality residual (C/GMRES ||F||), dimensionless
    QString status;            ///< solver status, e.g. "ok"; pass QStringLiteral (no allocation)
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
