#include "sim/SimulatedWorld.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <thread>

namespace swarm::sim {

namespace {

/// Independent generator seeds for each part, from one user seed (std::seed_seq mixes them).
std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream)
{
    std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
        static_cast<std::uint32_t>(stream)};
    std::array<std::uint32_t, 2> out{};
    sequence.generate(out.begin(), out.end());
    return (static_cast<std::uint64_t>(out[0]) << 32) | out[1];
}

constexpr std::uint64_t kRadioStream = 1, kMocapStream = 2, kDroneStreamBase = 100;

PoseSample poseOf(const vehicle::RigidBodyState &body)
{
    const Eigen::Matrix3d r = vehicle::QuadrotorDynamics::rotation(body.euler);
    return {body.position, Eigen::Quaterniond(r)};
}

} // namespace

SimulatedWorld::SimulatedWorld(std::vector<DroneSetup> drones, const SimulationSettings &settings)
    : m_settings(settings), m_dt(1.0 / settings.physicsRate),
      m_firmwareDivider(std::max(1, static_cast<int>(std::lround(settings.physicsRate / vehicle::OnboardFirmware::kRate))))
{
    std::vector<SimulatedCrazyflie *> radioDrones;
    std::vector<int> rigidBodies;
    for (std::size_t i = 0; i < drones.size(); ++i) {
        m_drones.push_back(std::make_unique<SimulatedCrazyflie>(drones[i], settings.sensors,
            streamSeed(settings.seed, kDroneStreamBase + i)));
        radioDrones.push_back(m_drones.back().get());
        rigidBodies.push_back(drones[i].rigidBodyId);
    }
    m_radio = std::make_unique<SimulatedRadio>(radioDrones, settings.radio, streamSeed(settings.seed, kRadioStream));
    m_mocap = std::make_unique<SimulatedMocap>(rigidBodies, settings.mocap, streamSeed(settings.seed, kMocapStream));
    m_previousBodies.resize(drones.size());
    m_currentBodies.resize(drones.size());
    m_samples.resize(drones.size());
    for (std::size_t i = 0; i < m_drones.size(); ++i)
        m_currentBodies[i] = m_drones[i]->state().body;
}

Status SimulatedWorld::schedule(const Fault &fault)
{
    const bool onDongle = fault.kind == Fault::Kind::RadioBlackout;
    const int limit = onDongle ? std::numeric_limits<int>::max() : static_cast<int>(m_drones.size());
    if (fault.target >= limit || fault.target < (onDongle ? -1 : 0))
        return makeError(QStringLiteral("fault.target"),
            onDongle ? QStringLiteral("expected a dongle index or -1 for all, got %1").arg(fault.target)
                     : QStringLiteral("expected a drone index 0..%1, got %2").arg(m_drones.size() - 1).arg(fault.target));
    if (fault.kind == Fault::Kind::MotorFailure && (fault.motor < 0 || fault.motor > 3))
        return makeError(QStringLiteral("fault.motor"), QStringLiteral("expected 0..3, got %1").arg(fault.motor));
    if (!std::isfinite(fault.start) || fault.start < 0.0)
        return makeError(QStringLiteral("fault.start"), QStringLiteral("expected a time >= 0 s"));
    if (fault.hasEnd() && !(fault.end > fault.start))
        return makeError(QStringLiteral("fault.end"), QStringLiteral("expected a time after fault.start"));
    const bool share = fault.kind == Fault::Kind::MotorFailure || fault.kind == Fault::Kind::BatteryDrop;
    if (share && !(fault.value >= 0.0 && fault.value <= 1.0))
        return makeError(QStringLiteral("fault.value"), QStringLiteral("expected a share in 0..1"));
    if (fault.kind == Fault::Kind::Displaced && !(std::abs(fault.value) <= Fault::kMaxDisplacement))
        return makeError(QStringLiteral("fault.value"), QStringLiteral("expected a distance within +-%1 m").arg(Fault::kMaxDisplacement));
    m_faults.push_back({fault, false, false});
    return Done{};
}

void SimulatedWorld::setFaultActive(const Fault &fault, bool active)
{
    switch (fault.kind) {
    case Fault::Kind::MocapLoss:
        m_mocap->setLost(fault.target, active);
        break;
    case Fault::Kind::RadioBlackout:
        m_radio->setBlackout(fault.target, active);
        break;
    case Fault::Kind::MotorFailure:
        m_drones[static_cast<std::size_t>(fault.target)]->setMotorHealth(fault.motor, fault.value);
        break;
    case Fault::Kind::BatteryDrop:
        m_drones[static_cast<std::size_t>(fault.target)]->dropBattery(fault.value);
        break;
    case Fault::Kind::TipOver:
        m_drones[static_cast<std::size_t>(fault.target)]->setTippedOver(active);
        break;
    case Fault::Kind::Displaced:
        m_drones[static_cast<std::size_t>(fault.target)]->displace(Eigen::Vector3d(fault.value, 0.0, 0.0));
        break;
    }
}

void SimulatedWorld::applyFaults(double t)
{
    for (ScheduledFault &s : m_faults) {
        if (!s.started && t >= s.fault.start) {
            s.started = true;
            setFaultActive(s.fault, true);
        }
        if (s.fault.hasEnd() && s.started && !s.ended && t >= s.fault.end) {
            s.ended = true;
            setFaultActive(s.fault, false);
        }
    }
}

void SimulatedWorld::captureMocap(double t0, double t1)
{
    // Exposures fall between physics steps: interpolate the pose linearly (position) and
    // spherically (orientation) between the states at t0 and t1.
    while (m_mocap->nextCaptureTime() <= t1 + 1e-12) {
        const double s = m_mocap->nextCaptureTime();
        applyFaults(s);
        const double alpha = std::clamp((s - t0) / (t1 - t0), 0.0, 1.0);
        for (std::size_t i = 0; i < m_drones.size(); ++i) {
            const PoseSample before = poseOf(m_previousBodies[i]), after = poseOf(m_currentBodies[i]);
            m_samples[i].position = (1.0 - alpha) * before.position + alpha * after.position;
            m_samples[i].orientation = before.orientation.slerp(alpha, after.orientation);
        }
        m_mocap->capture(s, m_samples);
    }
}

void SimulatedWorld::stepOnce()
{
    const double t0 = static_cast<double>(m_tick) * m_dt;
    const double t1 = static_cast<double>(m_tick + 1) * m_dt;
    // Faults switch exactly at their times; packets that arrived by t0 change setpoints before
    // the stabilizer runs.
    applyFaults(t0);
    m_radio->advanceTo(t0);
    if (m_tick % static_cast<std::uint64_t>(m_firmwareDivider) == 0) {
        for (auto &drone : m_drones)
            drone->stepFirmware(t0);
    }
    std::swap(m_previousBodies, m_currentBodies);
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        m_drones[i]->stepPhysics(m_dt);
        m_currentBodies[i] = m_drones[i]->state().body;
    }
    ++m_tick;
    captureMocap(t0, t1);
    m_mocap->deliverUpTo(t1);
    m_clock.set(t1);
}

void SimulatedWorld::advanceTo(double t)
{
    while (static_cast<double>(m_tick + 1) * m_dt <= t + 1e-9)
        stepOnce();
    applyFaults(time());
    m_radio->advanceTo(time());
}

RealTimePacer::RealTimePacer(SimulatedWorld &world, double speed)
    : m_world(world), m_speed(speed), m_startSimTime(world.time())
{
}

void RealTimePacer::advanceTo(double t)
{
    const double wallTarget = (t - m_startSimTime) / m_speed;
    const double wait = wallTarget - m_wall.now();
    if (wait > 0.0)
        std::this_thread::sleep_for(std::chrono::duration<double>(wait));
    m_world.advanceTo(t);
}

} // namespace swarm::sim
