#pragma once

#include "engine/DroneStateEstimator.h"
#include "engine/FlightState.h"
#include "engine/PreflightCheck.h"
#include "radio/CrtpMessages.h"
#include "radio/SupervisorInfo.h"

#include <QString>

#include <cstdint>
#include <span>

namespace swarm::engine {

/// Something that happened: a state transition, a command, a safety rule firing, a phase.
/// kind is dotted ("state.hovering", "command.take_off", "safety.geofence", "mission.phase").
struct EngineEvent
{
    double t = 0.0;
    int drone = -1; ///< -1 for swarm-wide events
    QString kind;
    QString message;
};

/// One drone at one control tick, as it left for the radio.
struct DroneSample
{
    int drone = 0;
    DroneEstimate estimate;
    Eigen::Vector3d referencePosition = Eigen::Vector3d::Zero();
    Eigen::Vector3d referenceVelocity = Eigen::Vector3d::Zero();
    crtp::RpytSetpoint setpoint; ///< what was sent (zero thrust when the motors are off)
    FlightState state = FlightState::Idle;
    bool tracked = false; ///< a tracked pose within the mocap timeout
};

/// The engine's own timing at one tick (docs/architecture.md, Data flow of one control tick: every
/// tick is measured and logged).
struct TickTiming
{
    std::int64_t tick = 0;
    double t = 0.0;
    double loopPeriod = 0.0;           ///< s since the previous tick started
    double controllerTime = 0.0;       ///< s of wall time in the formation controller (0 when not flying)
    double latency = 0.0;              ///< s from the newest mocap frame's arrival to the setpoints' send
    double residual = 0.0;             ///< C/GMRES optimality residual (0 when not flying)
    const char *solverStatus = "idle"; ///< static string: "ok", "rejected", "idle", ...
    int shareMessages = 0; ///< state shares sent between drones this tick (FormationTick; 0 when not flying)
    int sharesLost = 0;    ///< of them lost this tick
};

/// Onboard telemetry of one drone (log subsystem + link statistics).
struct DroneTelemetry
{
    double batteryVoltage = 0.0;   ///< V, NaN until the log block streams
    double linkQuality = 0.0;      ///< %, cflib's link quality of recent acked packets (LinkStatistics)
    int supervisorState = -1;      ///< supervisor.info, -1 when unknown
    int supervisorKnown = 0;       ///< the bits of supervisor.info the drone reports (SupervisorInfo::knownBits)
    double ackRate = 1.0;          ///< share of the last 100 exchanges acked: 1 - the recent packet loss
    double meanRetries = 0.0;      ///< retransmissions per acked packet, over the last 100 acked
    std::uint64_t packetsSent = 0; ///< exchanges since the session started ...
    std::uint64_t packetsLost = 0; ///< ... and those never acked
};

/// What an operator needs to see of a drone before it may fly, published a few times a second
/// (EngineSettings::readinessPeriod): the firmware supervisor's state, the pre-flight checklist
/// and whether the operator authorised its next take-off.
struct DroneReadiness
{
    radio::SupervisorInfo supervisor; ///< as last reported; every flag unknown before that
    PreflightReport preflight;        ///< its checklist now, for a drone on the ground; empty otherwise
    bool authorised = false;
};

/// Receives everything the engine produces, on the engine thread: implementations must not
/// block (the run store queues; the UI snapshot copies).
class EngineObserver
{
public:
    virtual ~EngineObserver() = default;
    virtual void tickCompleted(const TickTiming &timing, std::span<const DroneSample> drones) = 0;
    virtual void eventRaised(const EngineEvent &event) = 0;
    virtual void telemetryReceived(double t, int drone, const DroneTelemetry &telemetry) = 0;
    /// up: station to drone; down: the ack payload the drone returned.
    virtual void packetExchanged(double t, int drone, bool up, const crtp::Packet &packet) = 0;
    /// Every EngineSettings::readinessPeriod; only a user interface needs it.
    virtual void readinessUpdated(double /*t*/, std::span<const DroneReadiness> /*drones*/) {}
};

} // namespace swarm::engine
