#pragma once

#include "control/CollisionSafetySettings.h"
#include "control/FormationController.h"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace swarm::control {

/// An airborne drone the filter does not steer (outside the formation: taking off, hovering,
/// landing, lost), at its estimate: every filtered drone keeps the barrier distance from it and
/// takes the pair's whole requirement, since the obstacle does not give way.
struct SafetyObstacle
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< m, world
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero(); ///< m/s, world
};

/**
 * The collision safety filter every formation controller's output passes through
 * (docs/controller.md, "Collision safety"): per pair of drones an exponential control barrier
 * function on h = |p_i - p_j|^2 - D^2 (relative degree 2 on the double integrator
 * p'' = f / m - g e_z), split half and half between the two drones, plus a right-hand-rule
 * sideways term that breaks the symmetric head-on deadlock a barrier alone stalls in. Against an
 * obstacle (SafetyObstacle) the drone alone meets the pair's barrier and side step.
 * Each drone's acceleration is projected onto its half-planes, then its tilt is limited as the
 * RPYT conversion would (control::toRpyt).
 *
 * Pairs are found by sweep and prune along x over an index kept sorted between ticks (insertion
 * sort, linear on nearly sorted data), so a tick costs O(n + pairs within cullDistance) plus
 * n x obstacles distance checks; apply() allocates nothing (the pair list has room for every pair
 * from create()).
 */
class CollisionSafetyFilter
{
public:
    /// collisionRadius: the mission's R_r [m]; mass [kg] and gravity [m/s^2] turn forces into
    /// accelerations; maxTilt [rad] the combined roll-pitch limit; maxObstacles the most obstacles
    /// one apply() is given. Errors name the settings field.
    static Result<CollisionSafetyFilter> create(int droneCount, int maxObstacles,
                                                const CollisionSafetySettings &settings, double collisionRadius,
                                                double mass, double gravity, double maxTilt);

    /// Filters the commanded forces in place (yaw rates and validity untouched). Preconditions
    /// (asserted): drones.size() == commands.size() == droneCount(), obstacles.size() <=
    /// maxObstacles. Returns the pairs (drone-drone and drone-obstacle) whose barrier constrained a
    /// drone this tick.
    int apply(std::span<const ControlledDrone> drones, std::span<ControlCommand> commands,
              std::span<const SafetyObstacle> obstacles = {});

    int droneCount() const { return static_cast<int>(m_order.size()); }
    const CollisionSafetySettings &settings() const { return m_settings; }
    /// D [m], the barrier distance.
    double barrierDistance() const { return m_distance; }

private:
    /// One barrier: drone i must keep n . a_i >= bound and drone j n . a_j <= -bound; j is
    /// kObstacle against an obstacle, which has no acceleration to correct.
    struct Pair
    {
        int i = 0, j = 0;
        Eigen::Vector3d normal = Eigen::Vector3d::Zero(); ///< p_i - p_j
        double bound = 0.0;                               ///< drone i's share of the pair's requirement [m^2/s^2]
    };
    static constexpr int kObstacle = -1;

    CollisionSafetyFilter(int droneCount, int maxObstacles, const CollisionSafetySettings &settings,
                          double collisionRadius, double mass, double gravity, double maxTilt);

    void findPairs(std::span<const ControlledDrone> drones, std::span<const SafetyObstacle> obstacles);
    /// The barrier's requirement on dp.(a_i - a_j) (docs/controller.md, "Collision safety").
    double requirement(const Eigen::Vector3d &dp, const Eigen::Vector3d &dv) const;
    void limitTilt(Eigen::Vector3d &acceleration) const;

    CollisionSafetySettings m_settings;
    double m_distance;
    double m_mass, m_gravity, m_tanTilt;
    std::size_t m_maxObstacles;
    std::vector<int> m_order; ///< drone indices by increasing x (sweep and prune)
    std::vector<Pair> m_pairs;
    std::vector<Eigen::Vector3d> m_acceleration;
};

} // namespace swarm::control
