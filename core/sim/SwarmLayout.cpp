#include "sim/SwarmLayout.h"

namespace swarm::sim {

std::vector<DroneSetup> droneGrid(const SwarmLayout &layout)
{
    std::vector<DroneSetup> setups;
    for (int i = 0; i < layout.drones; ++i) {
        DroneSetup s;
        s.name = QStringLiteral("cf%1").arg(i + 1);
        s.radioId = static_cast<std::uint8_t>(i + 1);
        s.dongle = i / layout.perDongle;
        s.rigidBodyId = i + 1;
        s.initialPosition = Eigen::Vector3d(layout.spacing * (i % layout.perRow), layout.spacing * (i / layout.perRow), 0.0);
        setups.push_back(s);
    }
    return setups;
}

} // namespace swarm::sim
