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
                           commander.emergencyStop();
                       else
                           ++m_unsupported;
                   },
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
        m_firmware.commander().emergencyStop(); // supervisor.c: stabilizer.stop != 0
}

void SimulatedCrazyflie::stepFirmware(double t)
{
    if (m_emergencyWatchdogArmed && t - m_emergencyWatchdogLast > kEmergencyWatchdogTimeout)
        m_firmware.commander().emergencyStop();

    vehicle::AttitudeEstimate estimate = vehicle::OnboardFirmware::estimateOf(m_state.body);
    if (m_sensors.gyroNoise > 0.0) {
        estimate.gyroX += m_gyroNoise(m_random);
        estimate.gyroY += m_gyroNoise(m_random);
        estimate.gyroZ += m_gyroNoise(m_random);
    }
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
    m_telemetry.supervisorState = static_cast<std::uint16_t>(m_firmware.commander().state());
}

} // namespace swarm::sim
