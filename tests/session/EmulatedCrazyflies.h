#pragma once

// Simulated Crazyflies (sim::SimulatedCrazyflie: the stock firmware, its log and parameter
// subsystems, the supervisor, physics) behind an emulated Crazyradio (tests/radio): the real
// driver's USB transfers reach them, and their acks carry what their nRF queued. Their world runs
// on the wall clock, stepped up to "now" whenever a packet arrives (a drone on the floor needs
// nothing more); the test reads their true state.

#include "EmulatedCrazyradio.h"

#include "mission/Mission.h"
#include "sim/SimulatedCrazyflie.h"

#include <chrono>
#include <memory>
#include <mutex>
#include <vector>

namespace swarm::session::test {

class EmulatedCrazyflies
{
public:
    /// One simulated Crazyflie per setup, on the mission's URIs (every drone on dongle 0).
    EmulatedCrazyflies(const mission::Mission &mission, std::vector<sim::DroneSetup> setups);

    std::shared_ptr<radio::test::EmulatedCrazyradio> dongle() const { return m_dongle; }
    /// The drone's true height [m] (physics, not mocap).
    double height(std::size_t drone) const;
    /// Its largest motor duty so far (0 = the motors never turned).
    double maxMotorDuty(std::size_t drone) const;

private:
    QByteArray respond(std::size_t drone, const QByteArray &bytes);
    void advanceToNow();

    mutable std::mutex m_mutex;
    std::chrono::steady_clock::time_point m_epoch = std::chrono::steady_clock::now();
    std::vector<std::unique_ptr<sim::SimulatedCrazyflie>> m_drones;
    std::vector<double> m_maxDuty;
    double m_dt;
    int m_firmwareDivider;
    std::uint64_t m_tick = 0;
    std::shared_ptr<radio::test::EmulatedCrazyradio> m_dongle;
};

} // namespace swarm::session::test
