#include "session/RunRecorder.h"

namespace swarm::session {

void RunRecorder::tickCompleted(const engine::TickTiming &timing, std::span<const engine::DroneSample> drones)
{
    for (const engine::DroneSample &d : drones) {
        log::SampleRecord &s = m_sample;
        s.drone = d.drone;
        s.t = timing.t;
        for (int k = 0; k < 3; ++k) {
            const auto i = static_cast<std::size_t>(k);
            s.position[i] = d.estimate.position[k];
            s.velocity[i] = d.estimate.velocity[k];
            s.referencePosition[i] = d.referencePosition[k];
            s.referenceVelocity[i] = d.referenceVelocity[k];
        }
        s.yaw = d.estimate.yaw;
        s.rollDeg = d.setpoint.roll;
        s.pitchDeg = d.setpoint.pitch;
        s.yawRateDegPerS = d.setpoint.yawRate;
        s.thrust = d.setpoint.thrust;
        s.flightState = d.state; // stored as its code (log::flightStateCode)
        m_store.record(s);
    }
    m_timing.tick = timing.tick;
    m_timing.t = timing.t;
    m_timing.loopPeriodS = timing.loopPeriod;
    m_timing.controllerS = timing.controllerTime;
    m_timing.latencyS = timing.latency;
    m_timing.residual = timing.residual;
    m_timing.shareMessages = timing.shareMessages;
    m_timing.sharesLost = timing.sharesLost;
    // The status is a string literal that rarely changes: convert it only when it does, the
    // record then shares the QString (no allocation per tick).
    if (timing.solverStatus != m_statusLiteral) {
        m_statusLiteral = timing.solverStatus;
        m_statusText = QString::fromLatin1(m_statusLiteral);
    }
    m_timing.status = m_statusText;
    m_store.record(m_timing);
}

void RunRecorder::eventRaised(const engine::EngineEvent &event)
{
    log::EventRecord e;
    e.t = event.t;
    if (event.drone >= 0)
        e.drone = event.drone;
    e.kind = event.kind;
    e.message = event.message;
    m_store.record(e);
}

void RunRecorder::telemetryReceived(double t, int drone, const engine::DroneTelemetry &telemetry)
{
    m_store.record(log::TelemetryRecord{drone, t, telemetry.batteryVoltage, telemetry.linkQuality, telemetry.supervisorState,
        telemetry.supervisorKnown});
}

void RunRecorder::packetExchanged(double t, int drone, bool up, const crtp::Packet &packet)
{
    const auto bytes = packet.bytes();
    m_store.record(log::RadioPacketRecord::make(t, drone, up ? log::PacketDirection::Up : log::PacketDirection::Down,
        bytes.data(), bytes.size()));
}

} // namespace swarm::session
