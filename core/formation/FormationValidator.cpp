#include "formation/FormationValidator.h"

#include <QStringList>

#include <cmath>

namespace swarm::formation {

namespace {

QString slotField(const QString &context, std::size_t index)
{
    return context + QStringLiteral(".slots[%1]").arg(index);
}

/// "drone 2" or "drones 2, 3".
QString dronesPhrase(const std::vector<int> &indices)
{
    QStringList parts;
    for (const int i : indices)
        parts << QString::number(i);
    return (indices.size() == 1 ? QStringLiteral("drone ") : QStringLiteral("drones "))
           + parts.join(QStringLiteral(", "));
}

QString joinIndices(const std::vector<int> &indices)
{
    QStringList parts;
    for (const int i : indices)
        parts << QString::number(i);
    return parts.join(QStringLiteral(", "));
}

} // namespace

Status FormationValidator::checkFinite(std::span<const Eigen::Vector3d> offsets,
                                       const QString &context)
{
    for (std::size_t i = 0; i < offsets.size(); ++i) {
        if (!offsets[i].allFinite()) {
            return makeError(slotField(context, i),
                             QStringLiteral("x, y, z must be finite metres, got (%1, %2, %3)")
                                 .arg(offsets[i].x())
                                 .arg(offsets[i].y())
                                 .arg(offsets[i].z()));
        }
    }
    return Done{};
}

Status FormationValidator::checkOffsets(std::span<const Eigen::Vector3d> offsets,
                                        const QString &context)
{
    if (offsets.empty()) {
        return makeError(context + QStringLiteral(".slots"),
                         QStringLiteral("a formation needs at least one drone"));
    }
    return checkFinite(offsets, context);
}

Status FormationValidator::checkSeparation(std::span<const Eigen::Vector3d> offsets,
                                           double collisionRadius, const QString &context)
{
    if (!(std::isfinite(collisionRadius) && collisionRadius >= 0.0)) {
        return makeError(
            QStringLiteral("controller.problem.collisionRadius"),
            QStringLiteral("must be a finite distance >= 0 m, got %1").arg(collisionRadius));
    }
    if (Status finite = checkFinite(offsets, context); !finite)
        return finite;
    for (std::size_t j = 1; j < offsets.size(); ++j) {
        for (std::size_t i = 0; i < j; ++i) {
            const double distance = (offsets[i] - offsets[j]).norm();
            if (distance < collisionRadius) {
                return makeError(slotField(context, j),
                                 QStringLiteral("slot %1 is %2 m from slot %3, closer than the "
                                                "collision radius %4 m")
                                     .arg(j)
                                     .arg(distance, 0, 'f', 3)
                                     .arg(i)
                                     .arg(collisionRadius, 0, 'f', 3));
            }
        }
    }
    return Done{};
}

Status FormationValidator::checkLeader(int leader, int droneCount, const QString &context)
{
    if (leader < 0 || leader >= droneCount) {
        return makeError(context + QStringLiteral(".leader"),
                         QStringLiteral("drone %1 is not in the swarm (drones 0..%2)")
                             .arg(leader)
                             .arg(droneCount - 1));
    }
    return Done{};
}

Result<int> FormationValidator::resolveDrone(const QString &name, std::span<const QString> swarm,
                                             const QString &where)
{
    QStringList names;
    for (std::size_t i = 0; i < swarm.size(); ++i) {
        if (swarm[i] == name)
            return static_cast<int>(i);
        names << swarm[i];
    }
    return makeError(where, QStringLiteral("'%1' is not in the swarm (%2)")
                                .arg(name, names.isEmpty() ? QStringLiteral("no drones")
                                                           : names.join(QStringLiteral(", "))));
}

Status FormationValidator::checkFollowGraph(const InteractionGraph &graph,
                                            std::span<const int> anchors, int droneCount,
                                            const QString &context)
{
    const QString graphField = context + QStringLiteral(".graph");
    const QString anchorField = context + QStringLiteral(".anchors");
    if (graph.nodeCount() != droneCount) {
        return makeError(graphField, QStringLiteral("has %1 nodes but the swarm has %2 drones")
                                         .arg(graph.nodeCount())
                                         .arg(droneCount));
    }
    if (anchors.empty()) {
        return makeError(anchorField,
                         QStringLiteral("at least one drone must track the mission reference"));
    }
    std::vector<bool> anchored(static_cast<std::size_t>(droneCount), false);
    for (std::size_t k = 0; k < anchors.size(); ++k) {
        if (anchors[k] < 0 || anchors[k] >= droneCount) {
            return makeError(anchorField + QStringLiteral("[%1]").arg(k),
                             QStringLiteral("drone %1 is not in the swarm (drones 0..%2)")
                                 .arg(anchors[k])
                                 .arg(droneCount - 1));
        }
        anchored[static_cast<std::size_t>(anchors[k])] = true;
    }
    std::vector<bool> follows(static_cast<std::size_t>(droneCount), false);
    for (const GraphEdge &edge : graph.edges()) {
        follows[static_cast<std::size_t>(edge.from)] = true;
        if (!graph.isDirected())
            follows[static_cast<std::size_t>(edge.to)] = true;
    }
    std::vector<int> isolated;
    for (int i = 0; i < droneCount; ++i) {
        if (!anchored[static_cast<std::size_t>(i)] && !follows[static_cast<std::size_t>(i)])
            isolated.push_back(i);
    }
    if (!isolated.empty()) {
        return makeError(
            graphField,
            dronesPhrase(isolated)
                + (isolated.size() == 1
                       ? QStringLiteral(" follows nobody and tracks no mission reference")
                       : QStringLiteral(" follow nobody and track no mission reference")));
    }
    const std::vector<int> roots(anchors.begin(), anchors.end());
    const std::vector<int> cutOff = graph.nodesNotReaching(roots);
    if (!cutOff.empty()) {
        return makeError(graphField,
                         QStringLiteral("is disconnected: no chain of neighbours links %1 to an "
                                        "anchored drone (%2)")
                             .arg(dronesPhrase(cutOff), joinIndices(roots)));
    }
    return Done{};
}

} // namespace swarm::formation
