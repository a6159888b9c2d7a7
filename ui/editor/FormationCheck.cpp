#include "editor/FormationCheck.h"

#include "editor/SlotNames.h"

#include "formation/FormationValidator.h"
#include "formation/ReferenceGeneratorFactory.h"

#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarm::ui {

using formation::GraphEdge;
using formation::InteractionGraph;
using formation::Taxonomy;

namespace {

// docs/missions.md, formation.altitude: the mission validator refuses anything outside it.
constexpr double kMinAltitude = 0.1;
constexpr double kMaxAltitude = 5.0;

/// Two decimals, without the "-0.00" of a coordinate that is zero up to rounding.
QString metres(double value) { return QString::number(std::abs(value) < 0.005 ? 0.0 : value, 'f', 2); }

QString boxText(const Eigen::AlignedBox3d &box)
{
    return QStringLiteral("x [%1, %2], y [%3, %4], z [%5, %6] m")
        .arg(metres(box.min().x()), metres(box.max().x()), metres(box.min().y()), metres(box.max().y()),
             metres(box.min().z()), metres(box.max().z()));
}

/// Every pair closer than the collision radius, not only the first one FormationValidator
/// reports, so the canvas can paint all of them. The radius is the controller's R_r: the MPC's
/// collision term acts below R_r centre to centre (docs/controller.md), so slots closer than
/// that could never be held.
void addSeparationIssues(FormationCheck &check, const std::vector<Eigen::Vector3d> &positions, double radius,
                         const QStringList &names)
{
    for (std::size_t j = 1; j < positions.size(); ++j) {
        for (std::size_t i = 0; i < j; ++i) {
            const double distance = (positions[i] - positions[j]).norm();
            if (distance >= radius)
                continue;
            check.issues.push_back({QStringLiteral("%1 is %2 m from %3, closer than the collision radius R_r %4 m")
                                        .arg(slotNames::slot(names, static_cast<int>(j)))
                                        .arg(distance, 0, 'f', 3)
                                        .arg(slotNames::slot(names, static_cast<int>(i)))
                                        .arg(radius, 0, 'f', 2),
                                    {static_cast<int>(i), static_cast<int>(j)},
                                    {}});
        }
    }
}

void addGeofenceIssues(FormationCheck &check, const std::vector<Eigen::Vector3d> &positions,
                       const Eigen::AlignedBox3d &geofence, const QStringList &names)
{
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const Eigen::Vector3d &p = positions[i];
        if (geofence.contains(p))
            continue;
        check.issues.push_back({QStringLiteral("%1 at (%2, %3, %4) m is outside the geofence %5")
                                    .arg(slotNames::slot(names, static_cast<int>(i)))
                                    .arg(metres(p.x()), metres(p.y()), metres(p.z()), boxText(geofence)),
                                {static_cast<int>(i)},
                                {}});
    }
}

/// The follow graph and its roots as the reference generators see them (NeighbourReferenced:
/// the anchors; FormationLeader: the leader, with its own edges dropped and undirected edges
/// turned into "follows" pairs, exactly as FormationLeader::create does).
std::pair<InteractionGraph, std::vector<int>> followGraph(const formation::FormationSpec &spec, int count)
{
    if (spec.taxonomy == Taxonomy::NeighbourReferenced)
        return {spec.graph, spec.anchors};
    std::vector<GraphEdge> follow;
    for (const GraphEdge &edge : spec.graph.edges()) {
        if (edge.from != spec.leader)
            follow.push_back(edge);
        if (!spec.graph.isDirected() && edge.to != spec.leader)
            follow.push_back({edge.to, edge.from, edge.weight});
    }
    return {InteractionGraph(count, true, std::move(follow)), {spec.leader}};
}

/// FormationValidator's graph messages number drones from 0 ("drone 3", "drones 1, 2", "an
/// anchored drone (0)", its dronesPhrase and joinIndices); the operator reads the mission's names.
QString withDroneNames(QString text, const QStringList &names)
{
    static const QRegularExpression indices(QStringLiteral("\\b(drones? |anchored drone \\()(\\d+(?:, \\d+)*)"));
    QString named;
    qsizetype last = 0;
    for (QRegularExpressionMatchIterator it = indices.globalMatch(text); it.hasNext();) {
        const QRegularExpressionMatch match = it.next();
        QStringList list;
        for (const QString &index : match.captured(2).split(QStringLiteral(", ")))
            list << slotNames::drone(names, index.toInt());
        const QString lead = match.captured(1).startsWith(QStringLiteral("anchored")) ? match.captured(1) : QString();
        named += text.mid(last, match.capturedStart() - last) + lead + list.join(QStringLiteral(", "));
        last = match.capturedEnd();
    }
    return named + text.mid(last);
}

void addGraphIssues(FormationCheck &check, const FormationDraft &draft, const QStringList &names)
{
    const formation::FormationSpec &spec = draft.spec;
    if (!usesGraph(spec.taxonomy) || spec.graph.nodeCount() != draft.droneCount)
        return; // a size mismatch is reported by the factory below
    if (spec.taxonomy == Taxonomy::FormationLeader && (spec.leader < 0 || spec.leader >= draft.droneCount))
        return;
    const auto [graph, roots] = followGraph(spec, draft.droneCount);
    Status status = formation::FormationValidator::checkFollowGraph(graph, roots, draft.droneCount);
    if (status)
        return;
    FormationIssue issue{withDroneNames(status.error().what, names), {}, {}};
    if (!roots.empty()) {
        issue.slotIndices = graph.nodesNotReaching(roots);
        // The listed edges touching a cut-off drone are the ones that fail to connect it.
        for (const GraphEdge &edge : spec.graph.edges()) {
            const bool cut = std::find(issue.slotIndices.begin(), issue.slotIndices.end(), edge.from) != issue.slotIndices.end()
                             || std::find(issue.slotIndices.begin(), issue.slotIndices.end(), edge.to) != issue.slotIndices.end();
            if (cut)
                issue.edges.emplace_back(edge.from, edge.to);
        }
    }
    check.issues.push_back(std::move(issue));
}

} // namespace

FormationCheck FormationCheck::of(const FormationDraft &draft, const Eigen::AlignedBox3d &geofence,
                                  const QStringList &names)
{
    FormationCheck check;
    const formation::FormationSpec &spec = draft.spec;
    if (Status shape = spec.shape.check(draft.droneCount); !shape) {
        check.issues.push_back({shape.error().what, {}, {}});
    } else {
        const std::vector<Eigen::Vector3d> positions = *draft.slotPositions();
        if (!(spec.shape.altitude >= kMinAltitude && spec.shape.altitude <= kMaxAltitude)) {
            check.issues.push_back({QStringLiteral("altitude %1 m is outside [%2, %3] m")
                                        .arg(metres(spec.shape.altitude), metres(kMinAltitude), metres(kMaxAltitude)),
                                    {},
                                    {}});
        }
        addSeparationIssues(check, positions, spec.collisionRadius, names);
        addGeofenceIssues(check, positions, geofence, names);
        addGraphIssues(check, draft, names);
    }
    // The engine's own gate: whatever it refuses when the checks above found nothing (leader
    // out of range, graph of the wrong size, maxLead...) is reported in its words. While the
    // checks above name problems, its first refusal is one of them, in 0-based slot numbers.
    auto generator = formation::ReferenceGeneratorFactory::create(spec, draft.droneCount);
    if (!generator && check.issues.empty())
        check.issues.push_back({generator.error().toString(), {}, {}});

    for (const FormationIssue &issue : check.issues) {
        check.badSlots.insert(issue.slotIndices.begin(), issue.slotIndices.end());
        check.badEdges.insert(issue.edges.begin(), issue.edges.end());
    }
    check.valid = check.issues.empty();
    if (!check.valid) {
        check.summary = check.issues.front().text;
        return check;
    }
    double closest = std::numeric_limits<double>::infinity();
    const std::vector<Eigen::Vector3d> positions = *draft.slotPositions();
    for (std::size_t j = 1; j < positions.size(); ++j)
        for (std::size_t i = 0; i < j; ++i)
            closest = std::min(closest, (positions[i] - positions[j]).norm());
    check.summary = positions.size() < 2
        ? QStringLiteral("Valid: 1 slot inside the geofence")
        : QStringLiteral("Valid: %1 slots inside the geofence, closest pair %2 m apart (collision radius R_r %3 m)")
              .arg(positions.size())
              .arg(metres(closest), metres(spec.collisionRadius));
    return check;
}

} // namespace swarm::ui
