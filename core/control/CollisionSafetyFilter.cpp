#include "control/CollisionSafetyFilter.h"

#include <QtGlobal>

#include <algorithm>
#include <cmath>

namespace swarm::control {

namespace {

/// Sweeps of the cyclic projection: each drone's half-planes are projected on in turn, which
/// for one active neighbour is the exact least-change correction and with several converges to a
/// point of their intersection (three drones pressing on one another is the most seen).
constexpr int kProjectionSweeps = 4;

} // namespace

Result<CollisionSafetyFilter> CollisionSafetyFilter::create(int droneCount, int maxObstacles,
                                                            const CollisionSafetySettings &settings,
                                                            double collisionRadius, double mass, double gravity,
                                                            double maxTilt)
{
    if (Status valid = validate(settings); !valid)
        return valid.error();
    if (droneCount < 1)
        return makeError(QStringLiteral("CollisionSafetyFilter.droneCount"),
                         QStringLiteral("expected at least one drone"));
    if (maxObstacles < 0)
        return makeError(QStringLiteral("CollisionSafetyFilter.maxObstacles"),
                         QStringLiteral("expected zero or more obstacles"));
    if (!std::isfinite(collisionRadius) || collisionRadius <= 0.0 || !std::isfinite(mass) || mass <= 0.0
        || !std::isfinite(gravity) || gravity <= 0.0 || !std::isfinite(maxTilt) || maxTilt <= 0.0
        || maxTilt >= 1.5707963)
        return makeError(
            QStringLiteral("CollisionSafetyFilter"),
            QStringLiteral("expected a positive collision radius, mass and gravity and a tilt limit in (0, pi/2)"));
    if (settings.cullDistance <= settings.radiusFactor * collisionRadius)
        return makeError(QStringLiteral("CollisionSafetySettings.cullDistance"),
                         QStringLiteral("expected more than the barrier distance radiusFactor * R_r = %1 m")
                             .arg(settings.radiusFactor * collisionRadius));
    return CollisionSafetyFilter(droneCount, maxObstacles, settings, collisionRadius, mass, gravity, maxTilt);
}

CollisionSafetyFilter::CollisionSafetyFilter(int droneCount, int maxObstacles, const CollisionSafetySettings &settings,
                                             double collisionRadius, double mass, double gravity, double maxTilt)
    : m_settings(settings), m_distance(settings.radiusFactor * collisionRadius), m_mass(mass), m_gravity(gravity),
      m_tanTilt(std::tan(maxTilt)), m_maxObstacles(static_cast<std::size_t>(maxObstacles)),
      m_order(static_cast<std::size_t>(droneCount)), m_acceleration(static_cast<std::size_t>(droneCount))
{
    for (int k = 0; k < droneCount; ++k)
        m_order[static_cast<std::size_t>(k)] = k;
    const auto n = static_cast<std::size_t>(droneCount);
    m_pairs.reserve(n * (n - 1) / 2 + n * m_maxObstacles);
}

double CollisionSafetyFilter::requirement(const Eigen::Vector3d &dp, const Eigen::Vector3d &dv) const
{
    // h = |dp|^2 - D^2, h' = 2 dp.dv, h'' = 2 |dv|^2 + 2 dp.(a_i - a_j); the exponential
    // barrier h'' + k1 h' + k0 h >= 0 is dp.(a_i - a_j) >= -|dv|^2 - k1 dp.dv - k0 h / 2.
    const double k1 = 2.0 * m_settings.barrierRate;
    const double k0 = m_settings.barrierRate * m_settings.barrierRate;
    const double h = dp.squaredNorm() - m_distance * m_distance;
    return -dv.squaredNorm() - k1 * dp.dot(dv) - 0.5 * k0 * h;
}

void CollisionSafetyFilter::findPairs(std::span<const ControlledDrone> drones,
                                      std::span<const SafetyObstacle> obstacles)
{
    // Insertion sort by x: the drones barely move between ticks, so this is one pass.
    for (std::size_t a = 1; a < m_order.size(); ++a) {
        const int k = m_order[a];
        const double x = drones[static_cast<std::size_t>(k)].position.x();
        std::size_t b = a;
        for (; b > 0 && drones[static_cast<std::size_t>(m_order[b - 1])].position.x() > x; --b)
            m_order[b] = m_order[b - 1];
        m_order[b] = k;
    }
    const double cull = m_settings.cullDistance;
    m_pairs.clear();
    for (std::size_t a = 0; a < m_order.size(); ++a) {
        const ControlledDrone &di = drones[static_cast<std::size_t>(m_order[a])];
        for (std::size_t b = a + 1; b < m_order.size(); ++b) {
            const ControlledDrone &dj = drones[static_cast<std::size_t>(m_order[b])];
            if (dj.position.x() - di.position.x() >= cull)
                break;
            const Eigen::Vector3d dp = di.position - dj.position;
            const double d2 = dp.squaredNorm();
            if (d2 >= cull * cull || d2 < 1e-12) // coincident centres have no direction to push along
                continue;
            m_pairs.push_back({m_order[a], m_order[b], dp, 0.5 * requirement(dp, di.velocity - dj.velocity)});
        }
    }
    // Obstacles are few (the drones outside the formation): every drone against every one.
    for (std::size_t i = 0; i < drones.size(); ++i) {
        for (const SafetyObstacle &o : obstacles) {
            const Eigen::Vector3d dp = drones[i].position - o.position;
            const double d2 = dp.squaredNorm();
            if (d2 >= cull * cull || d2 < 1e-12)
                continue;
            m_pairs.push_back({static_cast<int>(i), kObstacle, dp, requirement(dp, drones[i].velocity - o.velocity)});
        }
    }
}

void CollisionSafetyFilter::limitTilt(Eigen::Vector3d &a) const
{
    // The thrust tilted by at most maxTilt: |a_xy| <= (a_z + g) tan(maxTilt), the direction of the
    // horizontal part kept, as toRpyt saturates.
    const double limit = std::max(0.0, a.z() + m_gravity) * m_tanTilt;
    const double horizontal = std::hypot(a.x(), a.y());
    if (horizontal > limit && horizontal > 0.0) {
        a.x() *= limit / horizontal;
        a.y() *= limit / horizontal;
    }
}

int CollisionSafetyFilter::apply(std::span<const ControlledDrone> drones, std::span<ControlCommand> commands,
                                 std::span<const SafetyObstacle> obstacles)
{
    Q_ASSERT(drones.size() == m_order.size() && commands.size() == m_order.size());
    Q_ASSERT(obstacles.size() <= m_maxObstacles);
    if (!m_settings.enabled || m_order.size() + obstacles.size() < 2)
        return 0;
    const Eigen::Vector3d gravity(0.0, 0.0, m_gravity);
    for (std::size_t k = 0; k < m_acceleration.size(); ++k) {
        m_acceleration[k] = commands[k].force / m_mass - gravity;
        limitTilt(m_acceleration[k]); // what the drone would really fly
    }
    findPairs(drones, obstacles);

    // The right-hand rule: where the nominal input presses into a barrier, each drone of the pair
    // also accelerates to its right (z up) of the line to the other, by rho times the push-back
    // it needs. Perpendicular to the pair's normal, it leaves that barrier unchanged; the two
    // drones go opposite ways, so a head-on pair passes left side to left side instead of
    // stopping nose to nose, and four drones meeting at a point turn into a roundabout. Against
    // an obstacle only drone i steps aside.
    int constrained = 0;
    const double rho = m_settings.sideStepGain;
    for (const Pair &pair : m_pairs) {
        Eigen::Vector3d &ai = m_acceleration[static_cast<std::size_t>(pair.i)];
        const double deficitI = pair.bound - pair.normal.dot(ai);
        const double deficitJ =
            pair.j == kObstacle ? 0.0 : pair.bound + pair.normal.dot(m_acceleration[static_cast<std::size_t>(pair.j)]);
        if (deficitI <= 0.0 && deficitJ <= 0.0)
            continue;
        ++constrained;
        const Eigen::Vector3d side(-pair.normal.y(), pair.normal.x(), 0.0); // e_z x (p_i - p_j)
        const double sideNorm = side.norm();
        if (rho <= 0.0 || sideNorm < 1e-9) // one above the other: no horizontal side to choose
            continue;
        const double length = pair.normal.norm();
        ai += (rho * std::max(0.0, deficitI) / length / sideNorm) * side;
        if (pair.j != kObstacle)
            m_acceleration[static_cast<std::size_t>(pair.j)] -=
                (rho * std::max(0.0, deficitJ) / length / sideNorm) * side;
    }
    for (int sweep = 0; sweep < kProjectionSweeps; ++sweep) {
        for (const Pair &pair : m_pairs) {
            const double n2 = pair.normal.squaredNorm();
            Eigen::Vector3d &ai = m_acceleration[static_cast<std::size_t>(pair.i)];
            if (const double slack = pair.normal.dot(ai) - pair.bound; slack < 0.0)
                ai -= (slack / n2) * pair.normal;
            if (pair.j == kObstacle)
                continue;
            Eigen::Vector3d &aj = m_acceleration[static_cast<std::size_t>(pair.j)];
            if (const double slack = -pair.normal.dot(aj) - pair.bound; slack < 0.0)
                aj += (slack / n2) * pair.normal;
        }
    }
    for (std::size_t k = 0; k < m_acceleration.size(); ++k) {
        limitTilt(m_acceleration[k]);
        commands[k].force = m_mass * (m_acceleration[k] + gravity);
    }
    return constrained;
}

} // namespace swarm::control
