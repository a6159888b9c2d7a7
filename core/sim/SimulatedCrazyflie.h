#pragma once

#include "radio/CrtpPacket.h"
#include "sim/DownlinkQueue.h"
#include "sim/OnboardLogging.h"
#include "sim/OnboardParameters.h"
#include "sim/SimulationSettings.h"
#include "vehicle/Battery.h"
#include "vehicle/OnboardFirmware.h"
#include "vehicle/QuadrotorDynamics.h"

#include <QString>

#include <random>

namespace swarm::sim {

/// How one simulated drone starts.
struct DroneSetup
{
    QString name = QStringLiteral("cf1");
    std::uint8_t radioId = 1;  ///< last byte of the radio address (packed-broadcast id)
    int dongle = 0;            ///< which simulated Crazyradio serves it
    int rigidBodyId = 1;       ///< id in the simulated mocap frames
    Eigen::Vector3d initialPosition = Eigen::Vector3d::Zero();
    double initialYaw = 0.0;   ///< rad
    double initialCharge = 1.0; ///< state of charge, 0..1
    vehicle::VehicleParameters vehicle;
    vehicle::FirmwareConfig firmware;
};

/// One Crazyflie as the ground station meets it: radio packets in as bytes, decoded with the same
/// CRTP codec the station uses; acks out with the nRF's queued downlink packet; the stock
/// firmware at 500 Hz; Newton-Euler physics with motor lag and a sagging battery at 1 kHz.
class SimulatedCrazyflie
{
public:
    SimulatedCrazyflie(const DroneSetup &setup, const OnboardSensorSettings &sensors, std::uint64_t seed);

    /// A unicast radio packet arrives at time t. Returns the ack payload: what the nRF had queued
    /// before this packet (answers to this packet ride on a later ack, as on the real radio).
    crtp::Packet receive(const crtp::Packet &packet, double t);
    /// A broadcast packet arrives (never acked).
    void receiveBroadcast(const crtp::Packet &packet, double t);

    /// One stabilizer step at time t (500 Hz).
    void stepFirmware(double t);
    /// One physics step of dt (1 kHz): battery load, rotor lag, rigid body, floor.
    void stepPhysics(double dt);

    /// The STM32 runs the firmware: false after the nRF powered it off (NrfCommand::SysOff) or
    /// reset into the bootloader; packets for the firmware are then dropped and the motors stop.
    bool firmwareRunning() const { return m_stmRunning; }
    /// Firmware boots so far, the first one included: each restart over the radio adds one.
    int boots() const { return m_boots; }

    // Fault injection.
    void setMotorHealth(int motor, double health);
    void dropBattery(double fraction) { m_battery.dropCharge(fraction); }
    /// Knocked over: it lies on its side on the floor (rolled 90 degrees, its rotors cannot lift
    /// it) until set upright again; its accelerometer then reads no gravity along z, which the
    /// firmware supervisor takes for a tumble.
    void setTippedOver(bool tipped) { m_tippedOver = tipped; }
    /// Put down elsewhere by hand: moved by `offset` where it stands (on the floor, at rest).
    void displace(const Eigen::Vector3d &offset);

    const DroneSetup &setup() const { return m_setup; }
    const vehicle::VehicleState &state() const { return m_state; }
    const vehicle::OnboardFirmware &firmware() const { return m_firmware; }
    /// The PWM duty the motors get now: the firmware's output, 0 while the STM32 is off.
    const Eigen::Vector4d &motorDuty() const { return m_actuators.duty; }
    const vehicle::Battery &battery() const { return m_battery; }
    double batteryVoltage() const { return m_batteryVoltage; }
    const OnboardParameters &parameters() const { return m_parameters; }

    std::uint64_t packetsReceived() const { return m_received; }
    /// Malformed packets: rejected without any change to the drone's state.
    std::uint64_t packetsRejected() const { return m_rejected; }
    /// Well-formed packets for services this model does not simulate (high-level commander,
    /// position setpoints, memory).
    std::uint64_t packetsUnsupported() const { return m_unsupported; }
    const Error &lastRejection() const { return m_lastRejection; }

private:
    void handle(const crtp::Packet &packet, double t);
    void handleParamWrite(int id);
    void handleNrfCommand(const crtp::NrfBootloaderCommand &command, double t);
    void handleArming(const crtp::ArmingRequest &request);
    /// A fresh firmware boot at time t: supervisor, commander (thrust lock), parameters, log blocks
    /// and the onboard clock start over; the body stays where it is.
    void bootFirmware(double t);
    void powerOffFirmware();
    vehicle::AttitudeEstimate sense(double t);
    void refreshTelemetry();

    DroneSetup m_setup;
    OnboardSensorSettings m_sensors;
    vehicle::ThrustMap m_thrustMap;
    vehicle::QuadrotorDynamics m_dynamics;
    vehicle::OnboardFirmware m_firmware;
    vehicle::Battery m_battery;
    vehicle::VehicleState m_state;
    vehicle::ActuatorInput m_actuators;
    double m_batteryVoltage = 0.0;
    double m_lowVoltageSince = -1.0;
    int m_lowVoltageParameter = -1; ///< id of pm.lowVoltage, looked up once

    OnboardParameters m_parameters;
    OnboardLogging m_logging;
    OnboardTelemetry m_telemetry;
    DownlinkQueue m_downlink;

    bool m_emergencyWatchdogArmed = false;
    double m_emergencyWatchdogLast = 0.0;

    bool m_stmRunning = true;
    int m_boots = 1;
    bool m_nrfResetInit = false;   ///< handleBootloaderCmd's resetInit
    bool m_tippedOver = false;
    double m_nrfResetAt = -1.0;    ///< pending nRF reset (after its msDelay(100)); < 0 none
    bool m_nrfResetToFirmware = true;
    Eigen::Vector3d m_lastVelocity = Eigen::Vector3d::Zero(); ///< for the accelerometer
    double m_lastSenseTime = -1.0;

    std::mt19937_64 m_random;
    std::normal_distribution<double> m_gyroNoise;

    std::uint64_t m_received = 0, m_rejected = 0, m_unsupported = 0;
    Error m_lastRejection;
};

} // namespace swarm::sim
