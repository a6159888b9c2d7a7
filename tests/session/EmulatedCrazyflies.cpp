#include "EmulatedCrazyflies.h"

#include "session/WorldSetup.h"
#include "vehicle/OnboardFirmware.h"

#include <cmath>

namespace swarm::session::test {

EmulatedCrazyflies::EmulatedCrazyflies(const mission::Mission &mission, std::vector<sim::DroneSetup> setups)
    : m_dt(1.0 / mission.simulation.physicsRate),
      m_firmwareDivider(std::max(1, static_cast<int>(std::lround(mission.simulation.physicsRate / vehicle::OnboardFirmware::kRate)))),
      m_dongle(radio::test::EmulatedCrazyradio::create())
{
    for (std::size_t i = 0; i < setups.size(); ++i) {
        m_drones.push_back(std::make_unique<sim::SimulatedCrazyflie>(
            setups[i], simulationSettings(mission.simulation).sensors, 1000 + i));
        m_maxDuty.push_back(0.0);
        radio::test::EmulatedCrazyradio::Drone d;
        const radio::RadioUri &uri = mission.drones[i].uri;
        d.address = uri.address;
        d.channel = uri.channel;
        d.rate = uri.rate;
        d.respond = [this, i](const QByteArray &bytes) { return respond(i, bytes); };
        m_dongle->addDrone(d);
    }
}

void EmulatedCrazyflies::advanceToNow()
{
    // The same order as sim::SimulatedWorld::stepOnce: firmware at its divider, then physics.
    const double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_epoch).count();
    while (static_cast<double>(m_tick + 1) * m_dt <= now) {
        const double t = static_cast<double>(m_tick) * m_dt;
        for (std::size_t i = 0; i < m_drones.size(); ++i) {
            if (m_tick % static_cast<std::uint64_t>(m_firmwareDivider) == 0)
                m_drones[i]->stepFirmware(t);
            m_drones[i]->stepPhysics(m_dt);
            m_maxDuty[i] = std::max(m_maxDuty[i], m_drones[i]->motorDuty().maxCoeff());
        }
        ++m_tick;
    }
}

QByteArray EmulatedCrazyflies::respond(std::size_t drone, const QByteArray &bytes)
{
    const std::lock_guard lock(m_mutex);
    advanceToNow();
    auto packet = crtp::Packet::fromBytes({reinterpret_cast<const std::uint8_t *>(bytes.constData()), static_cast<std::size_t>(bytes.size())});
    if (!packet)
        return QByteArray::fromHex("F3"); // not CRTP: the nRF acks with nothing
    const crtp::Packet ack = m_drones[drone]->receive(packet.value(), static_cast<double>(m_tick) * m_dt);
    const std::span<const std::uint8_t> out = ack.bytes();
    return QByteArray(reinterpret_cast<const char *>(out.data()), static_cast<qsizetype>(out.size()));
}

double EmulatedCrazyflies::height(std::size_t drone) const
{
    const std::lock_guard lock(m_mutex);
    return m_drones.at(drone)->state().body.position.z();
}

double EmulatedCrazyflies::maxMotorDuty(std::size_t drone) const
{
    const std::lock_guard lock(m_mutex);
    return m_maxDuty.at(drone);
}

} // namespace swarm::session::test
