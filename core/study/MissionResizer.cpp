#include "study/MissionResizer.h"

#include "formation/ShapeKind.h"
#include "formation/ShapeLayout.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace swarm::study {

namespace {

using mission::Mission;
using mission::Phase;

/// Why `shape` cannot hold `drones`, or nothing when it can.
std::optional<QString> refusal(const formation::Shape &shape, int drones, const QString &field)
{
    if (formation::ShapeLayout::admits(shape.kind, drones))
        return std::nullopt;
    return QStringLiteral("%1 %2 admits %3, not %4 drones")
        .arg(field, formation::shapeKindName(shape.kind), formation::ShapeLayout::admittedCounts(shape.kind))
        .arg(drones);
}

std::vector<mission::DroneEntry> makeDrones(const Mission &m, int drones)
{
    const mission::DroneEntry &model = m.drones.front();
    const std::vector<Eigen::Vector3d> starts =
        m.study->start.slotPositions(drones, QStringLiteral("study.start")).value();
    std::vector<mission::DroneEntry> made;
    for (int i = 0; i < drones; ++i) {
        mission::DroneEntry d = model;
        d.name = QStringLiteral("cf%1").arg(i + 1);
        d.rigidBodyId = i + 1;
        d.uri.dongleIndex = model.uri.dongleIndex + i / MissionResizer::kDronesPerDongle;
        // Unique per dongle and channel, as the packed broadcast addresses a drone by it.
        d.uri.address.back() = static_cast<std::uint8_t>(i + 1);
        d.initialPosition = starts[static_cast<std::size_t>(i)];
        d.initialPosition.z() = 0.0;
        made.push_back(d);
    }
    return made;
}

/// How far the slots of any formation of the mission reach from its reference point, in xy.
double slotReach(const Mission &m, int drones)
{
    double reach = 0.0;
    const auto add = [&](const formation::FormationSpec &f) {
        // resize() checked that every shape admits the count.
        const std::vector<Eigen::Vector3d> offsets = f.shape.slotOffsets(drones).value();
        for (const Eigen::Vector3d &offset : offsets)
            reach = std::max(reach, offset.head<2>().norm());
    };
    add(m.formation);
    for (const Phase &p : m.phases) {
        if (p.kind == Phase::Kind::ChangeFormation)
            add(p.formation);
    }
    return reach;
}

/// Grows the fence (never shrinks it) to hold the starts and every slot along the reference
/// path: the formations' reference points and the trajectories' extents, each widened by the
/// slots' reach, as a formation may turn with its heading.
void growGeofence(Mission &m, int drones)
{
    Eigen::AlignedBox3d needed;
    for (const mission::DroneEntry &d : m.drones) {
        needed.extend(d.initialPosition
                      - Eigen::Vector3d(MissionResizer::kFenceMargin, MissionResizer::kFenceMargin, 0.1));
        needed.extend(d.initialPosition + Eigen::Vector3d::Constant(MissionResizer::kFenceMargin));
    }
    Eigen::AlignedBox2d path;
    double top = m.formation.shape.altitude;
    path.extend(m.formation.shape.centre);
    for (const Phase &p : m.phases) {
        switch (p.kind) {
        case Phase::Kind::TakeOff: top = std::max(top, p.height); break;
        case Phase::Kind::ChangeFormation:
            path.extend(p.formation.shape.centre);
            top = std::max(top, p.formation.shape.altitude);
            break;
        case Phase::Kind::Trajectory: {
            const formation::Trajectory &t = p.trajectory;
            if (t.kind == formation::TrajectoryKind::Line) {
                path.extend(Eigen::Vector2d(t.end.head<2>()));
                top = std::max(top, t.end.z());
            } else {
                const Eigen::Vector2d half = t.kind == formation::TrajectoryKind::Circle
                    ? Eigen::Vector2d::Constant(t.radius)
                    : Eigen::Vector2d(t.width / 2.0, t.depth / 2.0);
                path.extend(Eigen::Vector2d(t.centre - half));
                path.extend(Eigen::Vector2d(t.centre + half));
            }
            break;
        }
        default: break;
        }
    }
    const double widen = slotReach(m, drones) + MissionResizer::kFenceMargin;
    needed.extend(Eigen::Vector3d(path.min().x() - widen, path.min().y() - widen, 0.0));
    needed.extend(Eigen::Vector3d(path.max().x() + widen, path.max().y() + widen, top + MissionResizer::kFenceMargin));
    Eigen::AlignedBox3d &fence = m.safety.geofence;
    fence.extend(needed);
    fence.min() = (fence.min() * 10.0).array().floor() / 10.0; // dm, outward
    fence.max() = (fence.max() * 10.0).array().ceil() / 10.0;
}

} // namespace

ResizedMission MissionResizer::resize(const Mission &m, int drones)
{
    const int own = static_cast<int>(m.drones.size());
    if (!m.study) {
        if (drones == own)
            return {m, {}};
        return {std::nullopt,
                QStringLiteral("the mission has no study block, so it flies only with its own %1 drones").arg(own)};
    }
    if (std::optional<QString> no = refusal(m.study->start, drones, QStringLiteral("study.start.shape")))
        return {std::nullopt, *no};
    if (std::optional<QString> no = refusal(m.formation.shape, drones, QStringLiteral("formation.shape")))
        return {std::nullopt, *no};
    for (std::size_t i = 0; i < m.phases.size(); ++i) {
        const Phase &p = m.phases[i];
        if (p.kind != Phase::Kind::ChangeFormation)
            continue;
        if (std::optional<QString> no =
                refusal(p.formation.shape, drones, QStringLiteral("phases[%1].formation.shape").arg(i)))
            return {std::nullopt, *no};
    }
    if (m.formation.leader >= drones)
        return {std::nullopt,
                QStringLiteral("formation.leader is drone %1, not among %2 drones")
                    .arg(m.formation.leader + 1)
                    .arg(drones)};
    for (std::size_t i = 0; i < m.faults.size(); ++i) {
        const mission::FaultEntry &f = m.faults[i];
        if (f.kind != mission::FaultEntry::Kind::RadioBlackout && f.target >= drones)
            return {
                std::nullopt,
                QStringLiteral("faults[%1] names drone %2, not among %3 drones").arg(i).arg(f.target + 1).arg(drones)};
    }
    if (m.preflight.minDrones > drones)
        return {
            std::nullopt,
            QStringLiteral("preflight.minDrones is %1, more than %2 drones").arg(m.preflight.minDrones).arg(drones)};

    Mission resized = m;
    resized.drones = makeDrones(m, drones);
    growGeofence(resized, drones);
    return {std::move(resized), {}};
}

} // namespace swarm::study
