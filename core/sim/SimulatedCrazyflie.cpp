#include "sim/SimulatedCrazyflie.h"

#include "radio/CrtpMessages.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace swarm::sim {

namespace {
constexpr double kEmergencyWatchdogTimeout = 1.0; // supervisor.c DEFAULT_EMERGENCY_STOP_WATCHDOG_TIMEOUT
constexpr double kLowVoltageHold = 5.0;           // pm: below pm.lowVoltage for 5 s -> low power
constexpr std::uint8_t kProtocolVersion = 12;     // crtp.h, firmware 2026.04+
constexpr std::uint8_t kLegacyProtocolVersion = 11; // any value < 12: clients use port-6 e-stop
// crazyflie2-nrf-firmware src/main.c handleBootloaderCmd: msDelay(100) before NVIC_SystemReset.
constexpr double kNrfResetDelay = 0.1;
constexpr double kGravity = 9.80665;

template <class... Ts>
struct Overloaded : Ts...
{
    using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

float readFloat(const crtp::ParamValue &value)
{
    float f = 0.0f;
    static_assert(sizeof f == 4);
    std::memcpy(&f, value.bytes.data(), sizeof f);
    return f;
}
} // namespace

SimulatedCrazyflie::SimulatedCrazyflie(const DroneSetup &setup, const OnboardSensorSettings &sensors,
    std::uint64_t seed)
    : m_setup(setup), m_sensors(sensors), m_thrustMap(setup.vehicle, setup.firmware.version),
      m_dynamics(setup.vehicle, m_thrustMap), m_firmware(setup.vehicle, setup.firmware),
      m_battery(setup.vehicle, setup.initialCharge), m_logging(setup.firmware.version), m_random(seed), m_gyroNoise(0.0, sensors.gyroNoise)
{
    m_lowVoltageParameter = m_parameters.idOf("pm", "lowVoltage");
    m_state.body.position = setup.initialPosition;
    m_state.body.euler.z() = setup.initialYaw;
    m_batteryVoltage = m_battery.terminalVoltage(setup.vehicle.batteryIdleCurrent);
    refreshTelemetry();
}

crtp::Packet SimulatedCrazyflie::receive(const crtp::Packet &packet, double t)
{
    const crtp::Packet ack = m_downlink.popForAck();
    handle(packet, t);
    return ack;
}

void SimulatedCrazyflie::receiveBroadcast(const crtp::Packet &packet, double t)
{
    handle(packet, t);
}

void SimulatedCrazyflie::handle(const crtp::Packet &packet, double t)
{
    ++m_received;
    Result<crtp::UplinkMessage> decoded = crtp::decodeUplink(packet);
    if (!decoded) {
        ++m_rejected;
        m_lastRejection = decoded.error();
        return;
    }
    // The nRF51 handles its own commands whatever the STM32 does; everything else goes over
    // syslink to the firmware, which must be running.
    if (const auto *nrf = std::get_if<crtp::NrfBootloaderCommand>(&decoded.value())) {
        handleNrfCommand(*nrf, t);
        return;
    }
    if (!m_stmRunning)
        return;
    const bool supervisorPort = traitsOf(m_setup.firmware.version).hasSupervisorPort;
    vehicle::Commander &commander = m_firmware.commander();
    std::visit(Overloaded{
                   [](const crtp::NullPacket &) {},
                   [&](const crtp::EchoRequest &echo) {
                       crtp::EchoReply reply;
                       reply.data = echo.data;
                       reply.size = echo.size;
                       m_downlink.push(crtp::encode(crtp::DownlinkMessage{reply}));
                   },
                   [&](const crtp::RpytSetpoint &s) {
                       commander.submitRpyt({s.roll, s.pitch, s.yawRate, s.thrust}, t);
                   },
                   [&](const crtp::StopSetpoint &) { commander.submitStop(t); },
                   [&](const crtp::EmergencyStop &stop) {
                       if (stop.legacy || supervisorPort)
                           m_firmware.requestEmergencyStop();
                       else
                           ++m_unsupported;
                   },
                   [&](const crtp::ArmingRequest &request) { handleArming(request); },
                   [](const crtp::NrfBootloaderCommand &) {},
                   [&](const crtp::EmergencyStopWatchdog &watchdog) {
                       if (!watchdog.legacy && !supervisorPort) {
                           ++m_unsupported;
                           return;
                       }
                       m_emergencyWatchdogArmed = true;
                       m_emergencyWatchdogLast = t;
                   },
                   [&](const crtp::GetProtocolVersion &) {
                       m_downlink.push(crtp::encode(crtp::DownlinkMessage{crtp::ProtocolVersionReply{
                           supervisorPort ? kProtocolVersion : kLegacyProtocolVersion}}));
                   },
                   [&](const auto &message) {
                       std::optional<crtp::DownlinkMessage> reply;
                       if (packet.port() == crtp::Port::Param) {
                           int written = -1;
                           reply = m_parameters.handle(crtp::UplinkMessage{message}, written);
                           if (written >= 0)
                               handleParamWrite(written);
                       } else if (packet.port() == crtp::Port::Log) {
                           reply = m_logging.handle(crtp::UplinkMessage{message}, t);
                       } else {
                           // Notify-stop, position/hover/full-state setpoints, external
                           // positions and the high-level commander are decoded but not
                           // simulated: SwarmStation flies with RPYT (thesis table 1).
                           ++m_unsupported;
                       }
                       if (reply)
                           m_downlink.push(crtp::encode(*reply));
                   },
               },
        decoded.value());
}

void SimulatedCrazyflie::handleParamWrite(int id)
{
    const OnboardParameters::Entry &entry = m_parameters.entry(id);
    if (entry.group == "stabilizer" && entry.name == "stop" && entry.value.bytes[0] != 0)
        m_firmware.requestEmergencyStop(); // supervisor.c: stabilizer.stop != 0
}

// platformservice.c armSystem (2023.06+) and crtp_supervisor.c CMD_ARM_SYSTEM (protocol 12): both
// call supervisorRequestArming and answer with the outcome.
void SimulatedCrazyflie::handleArming(const crtp::ArmingRequest &request)
{
    const vehicle::FirmwareTraits traits = traitsOf(m_setup.firmware.version);
    const bool known = request.legacy ? traits.timeoutLocks : traits.hasSupervisorPort;
    if (!known) {
        ++m_unsupported;
        return;
    }
    crtp::ArmingReply reply;
    reply.legacy = request.legacy;
    reply.success = m_firmware.requestArming(request.arm);
    reply.armed = m_firmware.supervisor().armed();
    reply.armedKnown = !request.legacy || traits.platformArmingReplyHasArmed;
    if (!reply.armedKnown)
        reply.armed = false;
    m_downlink.push(crtp::encode(crtp::DownlinkMessage{reply}));
}

// crazyflie2-nrf-firmware src/main.c handleBootloaderCmd.
void SimulatedCrazyflie::handleNrfCommand(const crtp::NrfBootloaderCommand &command, double t)
{
    switch (command.command) {
    case crtp::NrfCommand::ResetInit: {
        m_nrfResetInit = true;
        // [0xFF, 0xFE, 0xFF, NRF_FICR->DEVICEADDR (6 bytes)]; the address is per chip, here the
        // radio id so that it is stable.
        const std::uint8_t reply[] = {0xFF, 0xFE, 0xFF, m_setup.radioId, 0xE7, 0xE7, 0xE7, 0xE7, 0xC0};
        m_downlink.push(crtp::Packet::fromBytes(reply).value());
        break;
    }
    case crtp::NrfCommand::Reset:
        if (m_nrfResetInit && m_nrfResetAt < 0.0) {
            m_nrfResetAt = t + kNrfResetDelay;
            m_nrfResetToFirmware = command.toFirmware;
        }
        break;
    case crtp::NrfCommand::SysOff:
        powerOffFirmware();
        break;
    case crtp::NrfCommand::SysOn:
        bootFirmware(t); // pmSysBootloader(false): the STM32 starts the firmware
        break;
    case crtp::NrfCommand::AllOff:
        ++m_unsupported; // the whole platform off, the radio included: not modelled
        break;
    }
}

void SimulatedCrazyflie::powerOffFirmware()
{
    m_stmRunning = false;
    m_actuators.duty.setZero();
    m_downlink.clear();
}

void SimulatedCrazyflie::bootFirmware(double t)
{
    m_firmware = vehicle::OnboardFirmware(m_setup.vehicle, m_setup.firmware);
    m_parameters = OnboardParameters();
    m_lowVoltageParameter = m_parameters.idOf("pm", "lowVoltage");
    m_logging = OnboardLogging(m_setup.firmware.version, t);
    m_downlink.clear();
    m_emergencyWatchdogArmed = false;
    m_lowVoltageSince = -1.0;
    m_actuators.duty.setZero();
    m_stmRunning = true;
    ++m_boots;
}

// The IMU: the true attitude and body rates with gyro noise, and the accelerometer's specific
// force from the change of the true velocity since the last step (contact forces included, so 1 g
// up at rest, 0 in free fall), in the body frame.
vehicle::AttitudeEstimate SimulatedCrazyflie::sense(double t)
{
    vehicle::AttitudeEstimate estimate = vehicle::OnboardFirmware::estimateOf(m_state.body);
    if (m_sensors.gyroNoise > 0.0) {
        estimate.gyroX += m_gyroNoise(m_random);
        estimate.gyroY += m_gyroNoise(m_random);
        estimate.gyroZ += m_gyroNoise(m_random);
    }
    Eigen::Vector3d accelerationWorld = Eigen::Vector3d::Zero();
    if (m_lastSenseTime >= 0.0 && t > m_lastSenseTime)
        accelerationWorld = (m_state.body.velocity - m_lastVelocity) / (t - m_lastSenseTime);
    m_lastVelocity = m_state.body.velocity;
    m_lastSenseTime = t;
    const Eigen::Vector3d specificForce = accelerationWorld + Eigen::Vector3d(0.0, 0.0, kGravity);
    const Eigen::Vector3d body = vehicle::QuadrotorDynamics::rotation(m_state.body.euler).transpose() * specificForce / kGravity;
    estimate.accX = body.x();
    estimate.accY = body.y();
    estimate.accZ = body.z();
    return estimate;
}

void SimulatedCrazyflie::stepFirmware(double t)
{
    if (m_nrfResetAt >= 0.0 && t + 1e-9 >= m_nrfResetAt) {
        // NVIC_SystemReset of the nRF: the whole platform restarts, into the firmware or the
        // bootloader (GPREGRET 0x20 / 0x40).
        m_nrfResetAt = -1.0;
        m_nrfResetInit = false;
        if (m_nrfResetToFirmware)
            bootFirmware(t);
        else
            powerOffFirmware();
    }
    const vehicle::AttitudeEstimate estimate = sense(t);
    if (!m_stmRunning) {
        m_actuators.duty.setZero();
        return;
    }
    if (m_emergencyWatchdogArmed && t - m_emergencyWatchdogLast > kEmergencyWatchdogTimeout)
        m_firmware.requestEmergencyStop();

    m_actuators.duty = m_firmware.step(estimate, m_batteryVoltage, t);

    const float lowVoltage = readFloat(m_parameters.entry(m_lowVoltageParameter).value);
    if (m_firmware.filteredBatteryVoltage() < lowVoltage) {
        if (m_lowVoltageSince < 0.0)
            m_lowVoltageSince = t;
    } else {
        m_lowVoltageSince = -1.0;
    }
    refreshTelemetry();
    m_telemetry.powerState = (m_lowVoltageSince >= 0.0 && t - m_lowVoltageSince >= kLowVoltageHold) ? 3 : 0;
    m_logging.emitDue(t, m_telemetry, m_downlink);
}

void SimulatedCrazyflie::stepPhysics(double dt)
{
    const Eigen::Vector4d thrusts = m_dynamics.rotorThrusts(m_state.rotorSpeed, m_actuators.motorHealth);
    double thrustPow15 = 0.0;
    for (int i = 0; i < 4; ++i)
        thrustPow15 += thrusts[i] * std::sqrt(thrusts[i]);
    const double current = m_battery.loadCurrent(thrustPow15);
    m_batteryVoltage = m_battery.terminalVoltage(current);
    m_actuators.supplyVoltage = m_batteryVoltage;
    m_dynamics.step(m_state, m_actuators, dt);
    m_battery.discharge(current, dt);
    if (m_tippedOver) {
        m_state.body.position.z() = 0.0;
        m_state.body.velocity.setZero();
        m_state.body.bodyRate.setZero();
        m_state.body.euler.x() = M_PI / 2.0;
        m_state.body.euler.y() = 0.0;
    }
}

void SimulatedCrazyflie::displace(const Eigen::Vector3d &offset)
{
    m_state.body.position += offset;
}

void SimulatedCrazyflie::setMotorHealth(int motor, double health)
{
    m_actuators.motorHealth[motor] = std::clamp(health, 0.0, 1.0);
}

void SimulatedCrazyflie::refreshTelemetry()
{
    const vehicle::AttitudeEstimate estimate = vehicle::OnboardFirmware::estimateOf(m_state.body);
    const double filtered = m_firmware.filteredBatteryVoltage() > 0.0 ? m_firmware.filteredBatteryVoltage()
                                                                     : m_batteryVoltage;
    m_telemetry.batteryVoltage = static_cast<float>(filtered);
    m_telemetry.batteryLevel = static_cast<std::uint8_t>(std::lround(100.0 * vehicle::Battery::chargeForVoltage(filtered)));
    m_telemetry.roll = static_cast<float>(estimate.rollDeg);
    m_telemetry.pitch = static_cast<float>(estimate.pitchDeg);
    m_telemetry.yaw = static_cast<float>(estimate.yawDeg);
    m_telemetry.thrust = static_cast<float>(m_firmware.lastControl().thrust);
    m_telemetry.motors = m_firmware.motorCommands();
    m_telemetry.supervisorInfo = m_firmware.supervisorInfo();
}

} // namespace swarm::sim
