#pragma once

#include "control/CollisionSafetySettings.h"
#include "control/FormationController.h"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace swarm::control {

/**
 * The collision safety filter every formation controller's output passes through
 * (docs/controller.md, "Collision safety"): per pair of drones an exponential control barrier
 * function on h = |p_i - p_j|^2 - D^2 (relative degree 2 on the double integrator
 * p'' = f / m - g e_z), split half and half between the two drones, plus a right-hand-rule
 * sideways term that breaks the symmetric head-on deadlock a barrier alone stalls in.
 * Each drone's acceleration is projected onto its half-planes, then its tilt is limited as the
 * RPYT conversion would (control::toRpyt).
 *
 * Pairs are found by sweep and prune along x over an index kept sorted between ticks (insertion
 * sort, linear on nearly sorted data), so a tick costs O(n + pairs within cullDistance); apply()
 * allocates nothing (the pair list has room for every pair from create()).
 */
class CollisionSafetyFilter
{
public:
    /// collisionRadius: the mission's R_r [m]; mass [kg] and gravity [m/s^2] turn forces into
    /// accelerations; maxTilt [rad] the combined roll-pitch limit. Errors name the settings field.
    static Result<CollisionSafetyFilter> create(int droneCount, const CollisionSafetySettings &settings,
                                                double collisionRadius, double mass, double gravity, double maxTilt);

    /// Filters the commanded forces in place (yaw rates and validity untouched). Preconditions
    /// (asserted): drones.size() == commands.size() == droneCount(). Returns the pairs whose
    /// barrier constrained a drone this tick.
    int apply(std::span<const ControlledDrone> drones, std::span<ControlCommand> commands);

    int droneCount() const { return static_cast<int>(m_order.size()); }
    const CollisionSafetySettings &settings() const { return m_settings; }
    /// D [m], the barrier distance.
    double barrierDistance() const { return m_distance; }

private:
    /// One barrier: drone i must keep n . a_i >= bound and drone j n . a_j <= -bound.
    struct Pair
    {
        int i = 0, j = 0;
        Eigen::Vector3d normal = Eigen::Vector3d::Zero(); ///< p_i - p_j
        double bound = 0.0;                               ///< half of the pair's requirement [m^2/s^2]
    };

    CollisionSafetyFilter(int droneCount, const CollisionSafetySettings &settings, double collisionRadius, double mass,
                          double gravity, double maxTilt);

    void findPairs(std::span<const ControlledDrone> drones);
    void limitTilt(Eigen::Vector3d &acceleration) const;

    CollisionSafetySettings m_settings;
    double m_distance;
    double m_mass, m_gravity, m_tanTilt;
    std::vector<int> m_order; ///< drone indices by increasing x (sweep and prune)
    std::vector<Pair> m_pairs;
    std::vector<Eigen::Vector3d> m_acceleration;
};

} // namespace swarm::control
