#include "formation/Trajectory.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarm::formation {

namespace {

/// Minimum-jerk blend s(u) = 10u^3 - 15u^4 + 6u^5 and its derivative ds/du.
std::pair<double, double> minimumJerk(double u)
{
    const double u2 = u * u, u3 = u2 * u;
    return {u3 * (10.0 - 15.0 * u + 6.0 * u2), u2 * (30.0 - 60.0 * u + 30.0 * u2)};
}

/// The trajectory itself, without the lead-in of the closed curves.
MissionReference curveReference(const Trajectory &trajectory, const MissionReference &origin, double duration, double elapsed)
{
    const double tau = std::clamp(elapsed, 0.0, duration);
    const bool moving = elapsed < duration && duration > 0.0;
    MissionReference r = MissionReference::hover(origin.position, origin.yaw);
    switch (trajectory.kind) {
    case TrajectoryKind::Line: {
        const auto [s, ds] = duration > 0.0 ? minimumJerk(tau / duration) : std::pair{1.0, 0.0};
        const Eigen::Vector3d delta = trajectory.end - origin.position;
        r.position = origin.position + s * delta;
        if (moving)
            r.velocity = ds / duration * delta;
        break;
    }
    case TrajectoryKind::Circle: {
        const double w = 2.0 * std::numbers::pi * trajectory.turns / duration;
        const double a = w * tau;
        r.position.head<2>() = trajectory.centre + trajectory.radius * Eigen::Vector2d(std::cos(a), std::sin(a));
        if (moving)
            r.velocity.head<2>() = trajectory.radius * w * Eigen::Vector2d(-std::sin(a), std::cos(a));
        break;
    }
    case TrajectoryKind::FigureEight: {
        const double w = 2.0 * std::numbers::pi * trajectory.loops / duration;
        const double a = w * tau;
        const double hx = 0.5 * trajectory.width, hy = 0.5 * trajectory.depth;
        r.position.head<2>() = trajectory.centre + Eigen::Vector2d(hx * std::sin(a), hy * std::sin(2.0 * a));
        if (moving)
            r.velocity.head<2>() = Eigen::Vector2d(hx * w * std::cos(a), 2.0 * hy * w * std::cos(2.0 * a));
        break;
    }
    }
    return r;
}

} // namespace

MissionReference trajectoryReference(const Trajectory &trajectory, const MissionReference &origin,
    double duration, double elapsed)
{
    MissionReference r = curveReference(trajectory, origin, duration, elapsed);
    const double tau = std::clamp(elapsed, 0.0, duration);
    const bool moving = elapsed < duration && duration > 0.0;
    if (trajectory.kind != TrajectoryKind::Line) {
        // The closed curves start where they start (a circle at centre + (radius, 0)), which is
        // seldom where the formation is: the gap to the origin fades out over the first
        // kCurveLeadIn seconds on a minimum-jerk profile, so the reference never steps.
        constexpr double kCurveLeadIn = 2.0; // s
        const double leadIn = std::min(kCurveLeadIn, 0.25 * duration);
        const Eigen::Vector2d gap = origin.position.head<2>() - curveReference(trajectory, origin, duration, 0.0).position.head<2>();
        if (leadIn > 0.0 && tau < leadIn && gap.squaredNorm() > 0.0) {
            const auto [s, ds] = minimumJerk(tau / leadIn);
            r.position.head<2>() += (1.0 - s) * gap;
            if (moving)
                r.velocity.head<2>() -= ds / leadIn * gap;
        }
    }
    return r;
}

} // namespace swarm::formation
