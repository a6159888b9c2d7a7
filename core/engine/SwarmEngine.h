#pragma once

#include "engine/CommandQueue.h"
#include "engine/DroneFlight.h"
#include "engine/DronePilot.h"
#include "engine/EngineObserver.h"
#include "engine/EngineSettings.h"
#include "engine/FlightFailureDetector.h"
#include "engine/FormationManager.h"
#include "engine/HoverThrustLearner.h"
#include "engine/PoseWindow.h"
#include "engine/PreflightCheck.h"
#include "engine/SafetySupervisor.h"
#include "engine/SwarmTracker.h"
#include "radio/RadioLink.h"
#include "radio/TelemetryClient.h"

#include <atomic>
#include <deque>
#include <memory>
#include <vector>

namespace swarm::engine {

/**
 * The controller engine (docs/architecture.md, Data flow of one control tick). One tick: newest
 * mocap frame -> per-drone estimates -> replies from the radio (acks, telemetry) -> queued commands ->
 * safety supervisor -> per-drone flight state machine -> setpoints (the formation controller for
 * the drones in formation, a per-drone pilot for the others) -> one packet per drone on the
 * RadioLink -> observers (run store, UI snapshot).
 *
 * The engine does not know whether the radio and the mocap are simulated; it does not own a
 * clock either: EngineRunner calls tick() at the control rate, on real or virtual time.
 * Everything here runs on the engine thread except commands() and requestEmergencyStop(),
 * which any thread may call.
 */
class SwarmEngine
{
public:
    static Result<std::unique_ptr<SwarmEngine>> create(EngineSettings settings, radio::RadioLink &radio,
                                                       mocap::MocapSource &mocap);

    CommandQueue &commands() { return m_commands; }
    /// Stops every drone's motors before the next output, whatever is queued (atomic flag).
    void requestEmergencyStop() { m_emergencyRequested.store(true, std::memory_order_release); }
    void addObserver(EngineObserver *observer) { m_observers.push_back(observer); }

    /// One control tick at run time t [s]; t increases by about the control period each call.
    void tick(double t);

    const EngineSettings &settings() const { return m_settings; }
    std::size_t droneCount() const { return m_drones.size(); }
    FlightState state(std::size_t drone) const { return m_drones.at(drone).flight.state(); }
    const DroneSample &sample(std::size_t drone) const { return m_samples.at(drone); }
    const DroneTelemetry &telemetry(std::size_t drone) const { return m_drones.at(drone).telemetry; }
    const radio::SupervisorInfo &supervisor(std::size_t drone) const { return m_drones.at(drone).supervisor; }
    bool authorised(std::size_t drone) const { return m_drones.at(drone).authorised; }
    const TickTiming &timing() const { return m_timing; }
    const FormationManager &formation() const { return m_formation; }
    /// The pre-flight checklist of a drone on the ground, as it stands at time t.
    PreflightReport preflight(std::size_t drone, double t) const;
    /// Nothing is airborne and no lost drone is still coming down: every drone landed, was
    /// stopped, crashed or never flew.
    bool allDown() const;
    /// Some drone has taken off in this engine's life (a run in which nothing flew is not a flight).
    bool anyFlew() const { return m_anyFlew; }
    /// An event from outside the engine (the mission script), on the engine thread.
    void recordEvent(double t, int drone, const QString &kind, const QString &message)
    {
        raise(t, drone, kind, message);
    }
    /// A tick this many control periods after the previous one, with drones in the air, is a
    /// loop stall (event "engine.loop_stall"): their setpoints were that old.
    static constexpr double kLoopStall = 5.0;

    /// Fault drill: the formation controller's next `count` steps count as rejected.
    void injectControllerRejections(int count) { m_formation.injectRejections(count); }

private:
    struct Drone
    {
        Drone(const EngineDrone &d, double maxTilt, int index, const radio::TelemetrySettings &telemetrySettings,
              const SafetySettings &safety, const FlightTimeouts &timeouts)
            : flight(timeouts), pilot(d.vehicle, d.firmware, maxTilt), thrustMap(d.vehicle, d.firmware),
              telemetryClient(index, telemetrySettings), failures(safety)
        {}
        DroneFlight flight; ///< its state, the legal transitions and their timers
        DronePilot pilot;
        vehicle::ThrustMap thrustMap; ///< what its firmware makes of a thrust command
        HoverThrustLearner hoverThrust;
        PoseWindow restPoses; ///< fresh poses while on the ground, for the pre-flight check
        radio::TelemetryClient telemetryClient;
        FlightFailureDetector failures;
        DroneTelemetry telemetry;
        double lastAck = 0.0;
        double lastTelemetryRecord = -1.0;
        std::uint16_t intendedThrust = 0;    ///< of this tick's setpoint, before battery compensation
        std::uint64_t rejectedTelemetry = 0; ///< telemetry samples with a rejected value, seen so far
        double takeOffHeight = 1.0;
        double takeOffFromZ = 0.0; ///< m, its height when the take-off began
        /// Firmware before CRTP protocol 12 has no supervisor port: its emergency stop goes to
        /// the localization port and its arming request to the platform port (cflib).
        bool legacySupervisorPort = false;
        std::uint16_t supervisorMask = 0; ///< the supervisor.info bits its release sets (FirmwareTraits)
        radio::SupervisorInfo supervisor; ///< as last reported
        bool authorised = false;          ///< for its next take-off (AuthoriseCommand)
        bool armConfirmed = false;        ///< the firmware answered an arming request with "armed"
        bool stoppedByOperator = false;   ///< Emergency by StopCommand: stop setpoints, no lock
        /// Emergency just begun: a stop setpoint goes out before the emergency stop. The firmware
        /// zeroes the motors on the next 1 kHz step for a zero setpoint, while the supervisor's
        /// lock gates them only at its next 25 Hz tick (stabilizer.c, supervisor.c).
        bool cutThrustFirst = false;
        double landingFromZ = 0.0;   ///< m, its height when the landing began
        bool landingOverdue = false; ///< reported once per landing
        /// Firmware before 2023.06 re-arms the RPYT thrust lock after 0.5 s without setpoints:
        /// the first setpoint after such a gap must carry zero thrust (commander.c).
        bool gapRearmsThrustLock = false;
        bool releaseThrustLock = false; ///< send that zero-thrust setpoint next
    };

    SwarmEngine(EngineSettings settings, radio::RadioLink &radio, mocap::MocapSource &mocap);

    void pollRadio(double t);
    void handleCommands(double t);
    void apply(const EngineCommand &command, double t);
    void handle(const ConnectCommand &c, const EngineCommand &command, double t);
    void handle(const DisconnectCommand &c, const EngineCommand &command, double t);
    void handle(const TakeOffCommand &c, const EngineCommand &command, double t);
    void handle(const GoToFormationCommand &, const EngineCommand &command, double t);
    void handle(const MoveFormationCommand &c, const EngineCommand &command, double t);
    void handle(const ChangeFormationCommand &c, const EngineCommand &command, double t);
    void handle(const SetControllerCommand &c, const EngineCommand &command, double t);
    void handle(const AuthoriseCommand &c, const EngineCommand &command, double t);
    void handle(const ArmCommand &c, const EngineCommand &command, double t);
    void handle(const RestartCommand &c, const EngineCommand &command, double t);
    void handle(const HoldCommand &c, const EngineCommand &command, double t);
    void handle(const LandCommand &c, const EngineCommand &command, double t);
    void handle(const StopCommand &c, const EngineCommand &command, double t);
    void handle(const EmergencyStopCommand &c, const EngineCommand &command, double t);
    void refuse(double t, int drone, const EngineCommand &command, const QString &why);
    /// Refuses `command` for drone i when it is in the air or lost (restart, disconnect: they
    /// act on drones that are down) and says so; false when the drone is down.
    bool refusedInTheAir(double t, std::size_t i, const EngineCommand &command);
    /// The drone's supervisor.info from its telemetry: an event for every change, and a drone
    /// that the firmware locked, or found tumbled or crashed, in flight leaves its flight.
    void readSupervisor(std::size_t drone, double t);
    /// An arming or disarming answer in an ack payload (port 9, or the platform port before 12).
    void handleArmingReply(std::size_t drone, const crtp::ArmingReply &reply, double t);
    /// Its firmware needs an arming request before its motors may run (supervisor.info says no
    /// auto-arm, and it is not armed).
    bool needsArming(std::size_t drone) const;
    void sendArmingRequest(std::size_t drone, bool arm, double t);
    /// A packet out of the tick's rhythm (arming, restart), reported to the observers like the rest.
    void sendNow(std::size_t drone, const crtp::Packet &packet, double t);
    /// Take-offs waiting for their drone to arm: start those that did, refuse those that timed out.
    void startArmedTakeOffs(double t);
    void startTakeOff(std::size_t drone, double t);
    /// Restarted drones whose firmware has had time to boot are connected again.
    void reconnectRestarted(double t);
    /// A landing that should have reached the floor by now is reported (once).
    void watchLanding(std::size_t drone, double t);
    void publishReadiness(double t);
    void applySafety(double t);
    /// A rule of the supervisor fired for one drone: the response.
    void respond(const SafetyAction &action, double t);
    /// Lost drones: recover those whose tracking or link returned, stop a blind one seen climbing,
    /// mark crashed those that came down.
    void superviseLost(double t);
    void recoverLost(std::size_t drone, double t, const QString &why);
    /// Drones whose motion contradicts their commands (FlightFailureDetector).
    void checkFailures(double t);
    /// Recovered drones that have hovered long enough rejoin the formation or land.
    void finishRecoveries(double t);
    void learnHoverThrust(double dt);
    /// Drones on the ground: their fresh poses into the pre-flight window.
    void watchGround(double t);
    /// Its poses cover the pre-flight's steady window: connected drones become ready then.
    bool trackedLongEnough(std::size_t drone, double t) const;
    /// Firmware without onboard battery compensation: each thrust command scaled for the
    /// drone's measured pm.vbat (vehicle::ThrustMap::commandAtSupply).
    void compensateBattery();
    double hoverForce(std::size_t drone) const;
    void advanceStates(double t);
    void computeSetpoints(double t, double dt);
    void send(double t);
    void publish(double t);

    /// Moves the drone's flight to `to` (DroneFlight::enter) with the event state.<to>; a move
    /// the state machine has no transition for changes nothing and raises engine.transition_refused.
    void transition(std::size_t drone, FlightState to, double t, const QString &reason);
    void connect(std::size_t drone, double t, const QString &reason);
    void emergencyStop(std::size_t drone, double t, const QString &reason);
    void land(std::size_t drone, double t, const QString &reason);
    void joinFormation(double t);
    /// Rebuilds the formation without the drones that left it; lands the rest if it fails.
    void refreshFormation(double t, const QString &why);
    void raise(double t, int drone, const QString &kind, const QString &message);
    /// m_obstacles: every airborne drone outside the formation, for the members' safety filter.
    void collectObstacles();
    std::vector<std::size_t> selected(const DroneSelection &selection) const;

    EngineSettings m_settings;
    radio::RadioLink &m_radio;
    mocap::MocapSource &m_mocap;
    SwarmTracker m_tracker;
    FormationManager m_formation;
    SafetySupervisor m_supervisor;
    PreflightCheck m_preflight;
    CommandQueue m_commands;
    std::atomic<bool> m_emergencyRequested{false};
    std::vector<EngineObserver *> m_observers;

    std::vector<Drone> m_drones;
    std::vector<DroneSample> m_samples;
    std::vector<DroneSafetyInput> m_safetyInputs;
    std::vector<control::SafetyObstacle> m_obstacles; ///< reserved for every drone: no allocation per tick
    std::vector<SafetyAction> m_actions;
    std::vector<DroneReadiness> m_readiness;
    double m_lastReadiness = -1.0;
    std::deque<EngineCommand> m_pending;
    TickTiming m_timing;
    radio::LinkReply m_reply;
    double m_lastTick = -1.0;
    std::int64_t m_tickCount = 0;
    bool m_formationDirty = false;
    bool m_anyFlew = false;
};

} // namespace swarm::engine
