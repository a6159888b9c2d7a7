// The scene view (issue 5): what the top and side views draw for known snapshots, read back
// from the plottables and items; trails, geofence, collision circles, graph edges, names,
// legend, equal aspect and the arrangement. SWARM_SCREENSHOT_DIR=<dir> also saves
// <dir>/scene-view.png of a synthetic flight.

#include "SyntheticSwarm.h"

#include "scene/SceneView.h"

#include <QDir>
#include <QTest>
#include <qcustomplot.h>

using namespace swarm;
using namespace swarm::ui;

namespace {

engine::DroneSample drone(int i, Eigen::Vector3d position, Eigen::Vector3d reference,
                          engine::FlightState state = engine::FlightState::InFormation)
{
    engine::DroneSample d;
    d.drone = i;
    d.estimate.position = position;
    d.estimate.valid = true;
    d.referencePosition = reference;
    d.state = state;
    d.tracked = true;
    return d;
}

engine::EngineSnapshot snapshot(double t, std::vector<engine::DroneSample> drones)
{
    engine::EngineSnapshot s;
    s.timing.t = t;
    s.sequence = static_cast<std::uint64_t>(t * 1000.0) + 1;
    s.drones = std::move(drones);
    return s;
}

engine::EngineSnapshot threeDrones(double t = 1.0)
{
    return snapshot(t, {drone(0, {0.5, -0.25, 1.0}, {0.6, -0.2, 1.1}),
                        drone(1, {-1.0, 0.75, 0.8}, {-1.0, 0.7, 1.0}, engine::FlightState::Hovering),
                        drone(2, {0.0, 1.5, 0.0}, {0.0, 1.5, 0.0}, engine::FlightState::Ready)});
}

formation::FormationSpec neighbourSpec(formation::InteractionGraph graph)
{
    formation::FormationSpec spec;
    spec.shape = formation::Shape::builtIn(formation::ShapeKind::Line, 0.5);
    spec.taxonomy = formation::Taxonomy::NeighbourReferenced;
    spec.graph = std::move(graph);
    spec.anchors = {0};
    return spec;
}

/// Shows the view (a hidden widget gets no resize events, so QCustomPlot has no viewport) and
/// lays the plot out now, as a paint would (afterLayout fits the ranges), then runs the replot
/// a new fit queues (the margins follow the new tick labels).
void layOut(SceneView &view)
{
    view.show();
    view.plot()->replot(QCustomPlot::rpImmediateRefresh);
    QCoreApplication::processEvents();
}

} // namespace

class TestSceneView : public QObject
{
    Q_OBJECT

private slots:
    void dronesAndReferencesAtTheirPositions();
    void dronesNeverLocatedAreNotDrawn();
    void centroidIsTheMeanOfTheReferences();
    void trailsGrowAndAreBounded();
    void trailRestartsWhenTimeGoesBack();
    void geofenceAndCollisionCircles();
    void graphEdges_data();
    void graphEdges();
    void formationSlots();
    void namesShown();
    void legendDescribesWhatIsShown();
    void equalAspectAndArrangement_data();
    void equalAspectAndArrangement();
    void viewGrowsForDronesOutsideTheFence();
    void screenshot();
};

void TestSceneView::dronesAndReferencesAtTheirPositions()
{
    SceneView view;
    const engine::EngineSnapshot s = threeDrones();
    view.setSnapshot(s);
    QCOMPARE(view.topView().droneCount(), 3);
    QCOMPARE(view.sideView().droneCount(), 3);
    for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d &p = s.drones[static_cast<std::size_t>(i)].estimate.position;
        const Eigen::Vector3d &r = s.drones[static_cast<std::size_t>(i)].referencePosition;
        QCOMPARE(view.topView().dronePoint(i), std::optional<QPointF>(QPointF(p.x(), p.y())));
        QCOMPARE(view.sideView().dronePoint(i), std::optional<QPointF>(QPointF(p.x(), p.z())));
        QCOMPARE(view.topView().referencePoint(i), std::optional<QPointF>(QPointF(r.x(), r.y())));
        QCOMPARE(view.sideView().referencePoint(i), std::optional<QPointF>(QPointF(r.x(), r.z())));
    }
    // Each drone graph holds its one point, no more, after several snapshots.
    view.setSnapshot(threeDrones(2.0));
    const auto *graph = view.plot()->findChild<QCPGraph *>(QStringLiteral("top.drone.1"));
    QVERIFY(graph);
    QCOMPARE(graph->data()->size(), 1);
    QCOMPARE(graph->data()->constBegin()->key, -1.0);
    QCOMPARE(graph->data()->constBegin()->value, 0.75);
}

void TestSceneView::dronesNeverLocatedAreNotDrawn()
{
    SceneView view;
    engine::EngineSnapshot s = threeDrones();
    s.drones[1].estimate.valid = false;
    view.setSnapshot(s);
    QVERIFY(!view.topView().dronePoint(1));
    QVERIFY(!view.sideView().referencePoint(1));
    QVERIFY(view.topView().labelText(1).isEmpty());
    QVERIFY(!view.topView().collisionCircle(1));
    QVERIFY(view.topView().dronePoint(0));
}

void TestSceneView::centroidIsTheMeanOfTheReferences()
{
    SceneView view;
    QVERIFY(!view.topView().centroid());
    view.setSnapshot(threeDrones());
    // (0.6 - 1.0 + 0.0) / 3, (-0.2 + 0.7 + 1.5) / 3, (1.1 + 1.0 + 0.0) / 3
    const QPointF top = *view.topView().centroid();
    const QPointF side = *view.sideView().centroid();
    QCOMPARE(top.x(), -0.4 / 3.0);
    QCOMPARE(top.y(), 2.0 / 3.0);
    QCOMPARE(side.x(), -0.4 / 3.0);
    QCOMPARE(side.y(), 2.1 / 3.0);
}

void TestSceneView::trailsGrowAndAreBounded()
{
    SceneView view;
    // 5 s at the main window's 30 Hz: every snapshot is a trail point.
    int n = 0;
    for (; n <= 150; ++n)
        view.setSnapshot(test::syntheticSnapshot(n / 30.0, static_cast<std::uint64_t>(n + 1)));
    QCOMPARE(view.topView().trailSize(0), 151);
    QCOMPARE(view.sideView().trailSize(2), 151);
    // 20 s more: the trail keeps the last 10 s only.
    for (; n <= 750; ++n)
        view.setSnapshot(test::syntheticSnapshot(n / 30.0, static_cast<std::uint64_t>(n + 1)));
    const TrailBuffer &trail = view.model().trail(0);
    QCOMPARE(view.topView().trailSize(0), static_cast<int>(trail.size()));
    QVERIFY2(trail.size() >= 300 && trail.size() <= 301, qPrintable(QString::number(trail.size())));
    QVERIFY(trail.newest().t - trail.at(0).t <= 10.0);
    // The trail's last point is the drone.
    const auto *curve = view.plot()->findChild<QCPCurve *>(QStringLiteral("top.trail.0"));
    QVERIFY(curve);
    const QPointF last((curve->data()->constEnd() - 1)->key, (curve->data()->constEnd() - 1)->value);
    QCOMPARE(std::optional<QPointF>(last), view.topView().dronePoint(0));
    // 1 kHz for 3 s: thinned to the ring's capacity, never more.
    const double t0 = n / 30.0;
    for (int k = 0; k < 3000; ++k)
        view.setSnapshot(test::syntheticSnapshot(t0 + k / 1000.0, static_cast<std::uint64_t>(n + k + 1)));
    QVERIFY(trail.size() <= trail.capacity());
    QVERIFY(view.topView().trailSize(1) <= static_cast<int>(trail.capacity()));
}

void TestSceneView::trailRestartsWhenTimeGoesBack()
{
    SceneView view;
    for (int n = 0; n < 60; ++n)
        view.setSnapshot(test::syntheticSnapshot(100.0 + n / 30.0, static_cast<std::uint64_t>(n + 1)));
    QCOMPARE(view.topView().trailSize(0), 60);
    view.setSnapshot(test::syntheticSnapshot(0.0, 1)); // a new run
    QCOMPARE(view.topView().trailSize(0), 1);
}

void TestSceneView::geofenceAndCollisionCircles()
{
    SceneView view;
    const Eigen::AlignedBox3d fence(Eigen::Vector3d(-2.0, -1.5, 0.0), Eigen::Vector3d(2.5, 1.0, 2.0));
    view.setGeofence(fence);
    view.setCollisionRadius(0.3);
    view.setSnapshot(threeDrones());
    QCOMPARE(view.topView().geofence(), QRectF(QPointF(-2.0, -1.5), QPointF(2.5, 1.0)));
    QCOMPARE(view.sideView().geofence(), QRectF(QPointF(-2.0, 0.0), QPointF(2.5, 2.0)));
    for (const SceneProjection *p : {&view.topView(), &view.sideView()}) {
        for (int i = 0; i < 3; ++i) {
            const QRectF circle = *p->collisionCircle(i);
            QCOMPARE(circle.width(), 0.3); // diameter R_r
            QCOMPARE(circle.height(), 0.3);
            QCOMPARE(circle.center(), *p->dronePoint(i));
        }
    }
    view.setCollisionRadius(0.5);
    QCOMPARE(view.topView().collisionCircle(2)->width(), 0.5);
}

void TestSceneView::graphEdges_data()
{
    QTest::addColumn<int>("taxonomy");
    QTest::addColumn<bool>("directed");
    QTest::addColumn<int>("edges");
    using formation::Taxonomy;
    QTest::newRow("neighbour, directed chain") << static_cast<int>(Taxonomy::NeighbourReferenced) << true << 2;
    QTest::newRow("neighbour, undirected ring") << static_cast<int>(Taxonomy::NeighbourReferenced) << false << 3;
    QTest::newRow("formation leader, chain") << static_cast<int>(Taxonomy::FormationLeader) << true << 2;
    QTest::newRow("virtual structure: no graph") << static_cast<int>(Taxonomy::VirtualStructure) << false << 0;
    QTest::newRow("leader-referenced: no graph") << static_cast<int>(Taxonomy::LeaderReferenced) << true << 0;
}

void TestSceneView::graphEdges()
{
    QFETCH(int, taxonomy);
    QFETCH(bool, directed);
    QFETCH(int, edges);
    SceneView view;
    view.resize(800, 800);
    formation::FormationSpec spec =
        neighbourSpec(directed ? formation::InteractionGraph::chain(3) : formation::InteractionGraph::cycle(3));
    spec.taxonomy = static_cast<formation::Taxonomy>(taxonomy);
    view.setFormation(spec);
    view.setSnapshot(threeDrones());
    layOut(view);
    view.setSnapshot(threeDrones(2.0)); // edge insets use the laid-out scale
    QCOMPARE(view.topView().edgeCount(), edges);
    QCOMPARE(view.sideView().edgeCount(), edges);
    QCOMPARE(view.topView().edgesHaveArrows(), directed && edges > 0);
    if (edges > 0) {
        // chain(3): drone 1 follows 0. The line runs from drone 1 towards drone 0, inset at both
        // ends, along the segment between them.
        const auto *line = view.plot()->findChild<QCPItemLine *>(QStringLiteral("top.edge.0"));
        QVERIFY(line);
        const QPointF a = line->start->coords();
        const QPointF b = line->end->coords();
        const QPointF p1 = *view.topView().dronePoint(directed ? 1 : 0);
        const QPointF p0 = *view.topView().dronePoint(directed ? 0 : 1);
        const double full = std::hypot(p0.x() - p1.x(), p0.y() - p1.y());
        QVERIFY(std::hypot(b.x() - a.x(), b.y() - a.y()) < full);
        const double cross = (b.x() - a.x()) * (p0.y() - p1.y()) - (b.y() - a.y()) * (p0.x() - p1.x());
        QVERIFY(std::abs(cross) < 1e-9);
        QVERIFY(std::hypot(a.x() - p1.x(), a.y() - p1.y()) < std::hypot(a.x() - p0.x(), a.y() - p0.y()));
    }
    // A drone that leaves the picture takes its edges with it.
    engine::EngineSnapshot s = threeDrones(3.0);
    s.drones[1].estimate.valid = false;
    view.setSnapshot(s);
    QCOMPARE(view.topView().edgeCount(), edges == 3 ? 1 : 0);
}

void TestSceneView::formationSlots()
{
    SceneView view;
    formation::FormationSpec spec = neighbourSpec(formation::InteractionGraph::cycle(3));
    spec.shape = formation::Shape::builtIn(formation::ShapeKind::Line, 0.5);
    spec.shape.altitude = 1.2;
    view.setSnapshot(threeDrones());
    view.setFormation(spec);
    const std::vector<Eigen::Vector3d> expected = spec.shape.slotPositions(3).value();
    std::vector<QPointF> side = view.sideView().formationSlots();
    QCOMPARE(side.size(), std::size_t(3));
    for (const QPointF &p : side)
        QCOMPARE(p.y(), 1.2);
    std::vector<QPointF> top = view.topView().formationSlots();
    QCOMPARE(top.size(), expected.size());
    for (const Eigen::Vector3d &e : expected)
        QVERIFY(std::find(top.begin(), top.end(), QPointF(e.x(), e.y())) != top.end());
}

void TestSceneView::namesShown()
{
    SceneView view;
    view.setDroneNames({QStringLiteral("alpha"), QStringLiteral("bravo")});
    engine::EngineSnapshot s = threeDrones();
    s.drones[1].tracked = false;
    view.setSnapshot(s);
    QCOMPARE(view.topView().labelText(0), QStringLiteral("alpha"));
    QCOMPARE(view.sideView().labelText(0), QStringLiteral("alpha"));
    QCOMPARE(view.topView().labelText(1), QStringLiteral("bravo · no mocap"));
    QCOMPARE(view.topView().labelText(2), QStringLiteral("drone 2")); // no name given
    const auto *label = view.plot()->findChild<QCPItemText *>(QStringLiteral("top.label.0"));
    QVERIFY(label && label->visible());
    QCOMPARE(label->position->coords(), *view.topView().dronePoint(0));

    formation::FormationSpec spec = neighbourSpec(formation::InteractionGraph::chain(3));
    spec.taxonomy = formation::Taxonomy::LeaderReferenced;
    spec.leader = 2;
    view.setFormation(spec);
    QCOMPARE(view.topView().labelText(2), QStringLiteral("drone 2 (leader)"));
    view.setDroneNames({QStringLiteral("a"), QStringLiteral("b"), QStringLiteral("c")});
    QCOMPARE(view.sideView().labelText(2), QStringLiteral("c (leader)"));
}

void TestSceneView::legendDescribesWhatIsShown()
{
    SceneView view;
    QCOMPARE(view.legendEntries(), QStringList{QStringLiteral("geofence")});
    view.setCollisionRadius(0.3);
    view.setSnapshot(threeDrones());
    const QStringList entries = view.legendEntries();
    for (const char *e : {"in formation", "hovering", "ready", "reference", "trail, last 10 s",
                          "collision circle, Ø R_r = 0.30 m", "centroid of references", "geofence"})
        QVERIFY2(entries.contains(QString::fromUtf8(e)), e);
    QVERIFY(!entries.contains(QStringLiteral("landing")));
    QVERIFY(!entries.contains(QStringLiteral("interaction graph")));
    view.setFormation(neighbourSpec(formation::InteractionGraph::cycle(3)));
    QVERIFY(view.legendEntries().contains(QStringLiteral("interaction graph")));
    QVERIFY(view.legendEntries().contains(QStringLiteral("formation slot (hover)")));
    view.setFormation(neighbourSpec(formation::InteractionGraph::chain(3)));
    QVERIFY(view.legendEntries().contains(QStringLiteral("follows → (interaction graph)")));
    QCOMPARE(view.plot()->legend->itemCount(), view.legendEntries().size());
}

void TestSceneView::equalAspectAndArrangement_data()
{
    QTest::addColumn<QSize>("size");
    QTest::addColumn<int>("arrangement");
    QTest::newRow("tall dock") << QSize(520, 900) << static_cast<int>(SceneLayout::Arrangement::Stacked);
    QTest::newRow("wide strip") << QSize(1400, 520) << static_cast<int>(SceneLayout::Arrangement::SideBySide);
}

void TestSceneView::equalAspectAndArrangement()
{
    QFETCH(QSize, size);
    QFETCH(int, arrangement);
    SceneView view;
    view.resize(size);
    view.setSnapshot(threeDrones());
    layOut(view);
    QCOMPARE(static_cast<int>(view.arrangement()), arrangement);
    const Eigen::AlignedBox3d &box = view.viewBox();
    double scale = 0.0;
    for (const SceneProjection *p : {&view.topView(), &view.sideView()}) {
        QCPAxisRect *rect = p->rect();
        const QCPRange x = rect->axis(QCPAxis::atBottom)->range();
        const QCPRange y = rect->axis(QCPAxis::atLeft)->range();
        QVERIFY(rect->width() > 100 && rect->height() > 100);
        const double sx = x.size() / rect->width();
        const double sy = y.size() / rect->height();
        QVERIFY2(std::abs(sx - sy) < 1e-9 * sx, "one metre as long on both axes");
        if (scale == 0.0)
            scale = sx;
        QVERIFY2(std::abs(sx - scale) < 1e-9 * sx, "one scale for both views");
        const bool top = p->plane() == SceneProjection::Plane::Top;
        constexpr double eps = 1e-9; // the limiting view fits its box exactly
        QVERIFY(x.lower <= box.min().x() + eps && x.upper >= box.max().x() - eps);
        QVERIFY(y.lower <= box.min()[top ? 1 : 2] + eps && y.upper >= box.max()[top ? 1 : 2] - eps);
    }
    if (view.arrangement() == SceneLayout::Arrangement::Stacked) // plan over elevation: x aligned
        QCOMPARE(view.topView().rect()->left(), view.sideView().rect()->left());
}

void TestSceneView::viewGrowsForDronesOutsideTheFence()
{
    SceneView view;
    view.setSnapshot(threeDrones());
    const Eigen::AlignedBox3d before = view.viewBox();
    QVERIFY(before.contains(view.model().geofence()));
    view.setSnapshot(snapshot(2.0, {drone(0, {6.0, 0.0, 1.0}, {6.0, 0.0, 1.0})}));
    QVERIFY(view.viewBox().contains(Eigen::Vector3d(6.0, 0.0, 1.0)));
    QVERIFY(view.viewBox().contains(before));
    // Back inside: the view stays (no breathing) until the geofence is set again.
    view.setSnapshot(threeDrones(3.0));
    QVERIFY(view.viewBox().contains(Eigen::Vector3d(6.0, 0.0, 1.0)));
    view.setGeofence(view.model().geofence());
    QVERIFY(!view.viewBox().contains(Eigen::Vector3d(6.0, 0.0, 1.0)));
}

void TestSceneView::screenshot()
{
    const QString dir = qEnvironmentVariable("SWARM_SCREENSHOT_DIR");
    if (dir.isEmpty())
        QSKIP("set SWARM_SCREENSHOT_DIR to save scene-view.png");
    SceneView view;
    view.resize(1000, 760);
    view.setDroneNames(test::syntheticNames());
    view.setFormation(test::syntheticFormation());
    view.setGeofence(Eigen::AlignedBox3d(Eigen::Vector3d(-2.5, -2.5, 0.0), Eigen::Vector3d(2.5, 2.5, 2.0)));
    view.setCollisionRadius(0.3);
    for (int n = 0; n <= 12 * 30; ++n)
        view.setSnapshot(test::syntheticSnapshot(n / 30.0, static_cast<std::uint64_t>(n + 1)));
    view.show();
    layOut(view);
    QVERIFY(view.grab().save(QDir(dir).filePath(QStringLiteral("scene-view.png"))));
    view.resize(560, 900); // a tall dock: plan over elevation
    layOut(view);
    QCOMPARE(view.arrangement(), SceneLayout::Arrangement::Stacked);
    QVERIFY(view.grab().save(QDir(dir).filePath(QStringLiteral("scene-view-stacked.png"))));
}

QTEST_MAIN(TestSceneView)
#include "tst_sceneview.moc"
