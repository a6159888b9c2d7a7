// The scene view (issues 5 and 12): what the top and side views draw for known snapshots, read
// back from the plottables and items; trails, geofence, collision circles, graph edges, names,
// legend, equal aspect and the arrangement; zoom by the wheel, pan by a drag, the fit buttons
// and keys, names that keep apart (judged on the painted boxes and the pixels), slots that
// follow the formation, the layout at the tab sizes of docs/gui.md. SWARM_SCREENSHOT_DIR=<dir>
// also saves <dir>/scene-view.png of a synthetic flight.

#include "SyntheticSwarm.h"

#include "scene/SceneNavigator.h"
#include "scene/SceneView.h"
#include "style/DroneStyle.h"

#include <QDir>
#include <QScrollArea>
#include <QScrollBar>
#include <QTest>
#include <QToolButton>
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

/// The world point (x, vertical) at `pixel` of a view, from its axes as laid out.
QPointF worldAt(const SceneProjection &p, QPointF pixel)
{
    return {p.rect()->axis(QCPAxis::atBottom)->pixelToCoord(pixel.x()), p.rect()->axis(QCPAxis::atLeft)->pixelToCoord(pixel.y())};
}

QPointF pixelOf(const SceneProjection &p, QPointF world)
{
    return {p.rect()->axis(QCPAxis::atBottom)->coordToPixel(world.x()), p.rect()->axis(QCPAxis::atLeft)->coordToPixel(world.y())};
}

double metresPerPixel(const SceneProjection &p)
{
    return p.rect()->axis(QCPAxis::atBottom)->range().size() / p.rect()->width();
}

void wheel(SceneView &view, QPointF at, int notches)
{
    QWheelEvent event(at, view.plot()->mapToGlobal(at), QPoint(), QPoint(0, 120 * notches), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(view.plot(), &event);
    layOut(view);
}

void mouse(SceneView &view, QEvent::Type type, QPointF at, Qt::MouseButton button, Qt::MouseButtons held)
{
    QMouseEvent event(type, at, view.plot()->mapToGlobal(at), button, held, Qt::NoModifier);
    QCoreApplication::sendEvent(view.plot(), &event);
}

/// Four drones 0.3 m apart on a square, hovering at 1 m: the spacing the controller's R_r
/// allows.
engine::EngineSnapshot closeSquare(double t = 1.0)
{
    std::vector<engine::DroneSample> drones;
    for (int i = 0; i < 4; ++i) {
        const Eigen::Vector3d p(0.3 * (i % 2), 0.3 * (i / 2), 1.0);
        drones.push_back(drone(i, p, p, engine::FlightState::Hovering));
    }
    return snapshot(t, std::move(drones));
}

/// Every located drone's marker is inside both views, `margin` pixels from their edges.
void verifyDronesInside(const SceneView &view, double margin)
{
    for (const SceneProjection *p : {&view.topView(), &view.sideView()}) {
        const QRectF inner = QRectF(p->rect()->rect()).adjusted(margin, margin, -margin, -margin);
        for (int i = 0; i < view.model().droneCount(); ++i) {
            if (const auto point = p->dronePoint(i))
                QVERIFY2(inner.contains(pixelOf(*p, *point)), qPrintable(QStringLiteral("drone %1 at the edge or outside").arg(i)));
        }
    }
}

/// The pixels the name `prefix`label.`i` paints: the plot drawn with only that name opaque
/// against the plot drawn with every name transparent (the places stay: they do not depend on
/// colour).
std::vector<QPoint> inkOfName(SceneView &view, const QString &prefix, int i)
{
    std::vector<QCPItemText *> names;
    for (int k = 0; k < 4; ++k)
        names.push_back(view.plot()->findChild<QCPItemText *>(prefix + QStringLiteral("label.%1").arg(k)));
    std::vector<std::pair<QColor, QBrush>> styles;
    for (QCPItemText *n : names)
        styles.emplace_back(n->color(), n->brush());
    const auto render = [&](int shown) {
        for (int k = 0; k < 4; ++k) {
            names[static_cast<std::size_t>(k)]->setColor(k == shown ? styles[static_cast<std::size_t>(k)].first : Qt::transparent);
            names[static_cast<std::size_t>(k)]->setBrush(k == shown ? styles[static_cast<std::size_t>(k)].second : Qt::NoBrush);
        }
        view.plot()->replot(QCustomPlot::rpImmediateRefresh);
        return view.plot()->grab().toImage();
    };
    const QImage none = render(-1);
    const QImage one = render(i);
    for (int k = 0; k < 4; ++k) {
        names[static_cast<std::size_t>(k)]->setColor(styles[static_cast<std::size_t>(k)].first);
        names[static_cast<std::size_t>(k)]->setBrush(styles[static_cast<std::size_t>(k)].second);
    }
    std::vector<QPoint> out;
    for (int y = 0; y < one.height(); ++y) {
        for (int x = 0; x < one.width(); ++x) {
            if (one.pixel(x, y) != none.pixel(x, y))
                out.emplace_back(x, y);
        }
    }
    return out;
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
    void slotsFollowTheFormation();
    void namesShown();
    void legendDescribesWhatIsShown();
    void equalAspectAndArrangement_data();
    void equalAspectAndArrangement();
    void firstDataFrameTheSwarm();
    void fittedViewKeepsDronesInSight();
    void wheelZoomsAboutTheCursor_data();
    void wheelZoomsAboutTheCursor();
    void dragPans_data();
    void dragPans();
    void fitSwarmAndGeofence_data();
    void fitSwarmAndGeofence();
    void namesOfClosePairsDoNotOverlap_data();
    void namesOfClosePairsDoNotOverlap();
    void fitsTheTabSizes_data();
    void fitsTheTabSizes();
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
            QCOMPARE(circle.width(), 0.6); // radius R_r
            QCOMPARE(circle.height(), 0.6);
            QCOMPARE(circle.center(), *p->dronePoint(i));
        }
    }
    view.setCollisionRadius(0.5);
    QCOMPARE(view.topView().collisionCircle(2)->width(), 1.0);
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
    // No drone flies in formation yet: the slots are the shape's hover layout, where
    // go-to-formation takes the swarm.
    SceneView view;
    formation::FormationSpec spec = neighbourSpec(formation::InteractionGraph::cycle(3));
    spec.shape = formation::Shape::builtIn(formation::ShapeKind::Line, 0.5);
    spec.shape.altitude = 1.2;
    engine::EngineSnapshot hovering = threeDrones();
    for (engine::DroneSample &d : hovering.drones)
        d.state = engine::FlightState::Hovering;
    view.setSnapshot(hovering);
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

void TestSceneView::slotsFollowTheFormation()
{
    // The formation flies 2 m along x and 1 m along y from its shape's reference point (a
    // waypoint, jogs): the engine's references of the drones in formation are the slots now,
    // not the hover layout at the origin.
    SceneView view;
    formation::FormationSpec spec = test::syntheticFormation();
    view.setFormation(spec);
    const std::vector<Eigen::Vector3d> hover = spec.shape.slotPositions(4).value();
    const Eigen::Vector3d moved(2.0, 1.0, 0.0);
    std::vector<engine::DroneSample> drones;
    for (int i = 0; i < 4; ++i) {
        const Eigen::Vector3d slot = hover[static_cast<std::size_t>(3 - i)] + moved; // any assignment
        drones.push_back(drone(i, slot + Eigen::Vector3d(0.04, -0.03, 0.02), slot));
    }
    // Drone 3 left the formation and hovers elsewhere: its reference is no slot.
    drones[3].state = engine::FlightState::Hovering;
    drones[3].referencePosition = Eigen::Vector3d(-1.0, -1.0, 0.6);
    view.setSnapshot(snapshot(5.0, drones));
    for (const SceneProjection *p : {&view.topView(), &view.sideView()}) {
        const std::vector<QPointF> drawn = p->formationSlots();
        QCOMPARE(drawn.size(), std::size_t(3));
        for (int i = 0; i < 3; ++i)
            QVERIFY(std::find(drawn.begin(), drawn.end(), p->project(hover[static_cast<std::size_t>(3 - i)] + moved)) != drawn.end());
    }
    // Every drone down and hovering again: the slots are where go-to-formation would take them.
    for (engine::DroneSample &d : drones)
        d.state = engine::FlightState::Hovering;
    view.setSnapshot(snapshot(6.0, drones));
    const std::vector<QPointF> drawn = view.topView().formationSlots();
    QCOMPARE(drawn.size(), hover.size());
    for (const Eigen::Vector3d &h : hover)
        QVERIFY(std::find(drawn.begin(), drawn.end(), QPointF(h.x(), h.y())) != drawn.end());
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
    // Laid out, each name sits next to its drone: its painted box a few pixels from the marker.
    view.resize(700, 450);
    layOut(view);
    const auto *label = view.plot()->findChild<QCPItemText *>(QStringLiteral("top.label.0"));
    QVERIFY(label && label->visible());
    const QRectF box = view.topView().labels().paintedBox(0);
    const QPointF at = pixelOf(view.topView(), *view.topView().dronePoint(0));
    QVERIFY(!box.isEmpty());
    QVERIFY2(!box.contains(at) && box.adjusted(-12, -12, 12, 12).contains(at), "the name next to its drone");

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
                          "collision radius R_r = 0.30 m", "centroid of references", "geofence"})
        QVERIFY2(entries.contains(QString::fromUtf8(e)), e);
    QVERIFY(!entries.contains(QStringLiteral("landing")));
    QVERIFY(!entries.contains(QStringLiteral("interaction graph")));
    view.setFormation(neighbourSpec(formation::InteractionGraph::cycle(3)));
    QVERIFY(view.legendEntries().contains(QStringLiteral("interaction graph")));
    QVERIFY(view.legendEntries().contains(QStringLiteral("formation slot")));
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
    QVERIFY(view.viewport().fitted());
    const Eigen::AlignedBox3d box = *view.viewport().fitted();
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
        QCOMPARE(x.center(), view.viewport().centre().x()); // shared x
        const bool top = p->plane() == SceneProjection::Plane::Top;
        constexpr double eps = 1e-9; // the limiting view fits its box exactly
        QVERIFY(x.lower <= box.min().x() + eps && x.upper >= box.max().x() - eps);
        QVERIFY(y.lower <= box.min()[top ? 1 : 2] + eps && y.upper >= box.max()[top ? 1 : 2] - eps);
    }
    if (view.arrangement() == SceneLayout::Arrangement::Stacked) // plan over elevation: x aligned
        QCOMPARE(view.topView().rect()->left(), view.sideView().rect()->left());
}

void TestSceneView::firstDataFrameTheSwarm()
{
    // Before data the view shows the geofence; the first located drones frame the swarm, much
    // closer; later snapshots leave the frame alone.
    SceneView view;
    view.resize(700, 450);
    view.setGeofence(Eigen::AlignedBox3d(Eigen::Vector3d(-3.0, -3.0, 0.0), Eigen::Vector3d(3.0, 3.0, 2.5)));
    layOut(view);
    const double fenceScale = metresPerPixel(view.topView());
    QVERIFY(view.topView().rect()->axis(QCPAxis::atBottom)->range().contains(-3.0));
    engine::EngineSnapshot unlocated = closeSquare();
    for (engine::DroneSample &d : unlocated.drones)
        d.estimate.valid = false;
    view.setSnapshot(unlocated); // nothing to frame yet
    layOut(view);
    QCOMPARE(metresPerPixel(view.topView()), fenceScale);
    view.setSnapshot(closeSquare(2.0));
    layOut(view);
    const double swarmScale = metresPerPixel(view.topView());
    QVERIFY2(swarmScale < 0.5 * fenceScale, qPrintable(QStringLiteral("%1 m/px, the fence was %2").arg(swarmScale).arg(fenceScale)));
    verifyDronesInside(view, 20.0);
    // The swarm spans a good part of the view: 0.3 m at least 40 px.
    QVERIFY(0.3 / swarmScale >= 40.0);
    view.setSnapshot(closeSquare(3.0));
    layOut(view);
    QCOMPARE(metresPerPixel(view.topView()), swarmScale);
}

void TestSceneView::fittedViewKeepsDronesInSight()
{
    SceneView view;
    view.resize(700, 450);
    view.setSnapshot(threeDrones());
    layOut(view);
    const Eigen::AlignedBox3d before = *view.viewport().fitted();
    view.setSnapshot(snapshot(2.0, {drone(0, {6.0, 0.0, 1.0}, {6.0, 0.0, 1.0})}));
    layOut(view);
    QVERIFY(view.viewport().fitted()->contains(Eigen::Vector3d(6.0, 0.0, 1.0)));
    QVERIFY(view.viewport().fitted()->contains(before));
    verifyDronesInside(view, 5.0);
    // Back inside: the view stays (no breathing).
    view.setSnapshot(threeDrones(3.0));
    QVERIFY(view.viewport().fitted()->contains(Eigen::Vector3d(6.0, 0.0, 1.0)));
    // Once the operator zooms, the view is theirs: a drone may leave it.
    wheel(view, QRectF(view.topView().rect()->rect()).center(), 2);
    QVERIFY(!view.viewport().fitted());
    const double scale = metresPerPixel(view.topView());
    view.setSnapshot(snapshot(4.0, {drone(0, {9.0, 0.0, 1.0}, {9.0, 0.0, 1.0})}));
    layOut(view);
    QCOMPARE(metresPerPixel(view.topView()), scale);
    QVERIFY(!view.topView().rect()->axis(QCPAxis::atBottom)->range().contains(9.0));
}

void TestSceneView::wheelZoomsAboutTheCursor_data()
{
    QTest::addColumn<bool>("top");
    QTest::addColumn<int>("notches");
    QTest::newRow("top view, in") << true << 2;
    QTest::newRow("top view, out") << true << -3;
    QTest::newRow("side view, in") << false << 1;
    QTest::newRow("side view, out") << false << -2;
}

void TestSceneView::wheelZoomsAboutTheCursor()
{
    QFETCH(bool, top);
    QFETCH(int, notches);
    SceneView view;
    view.resize(700, 450);
    view.setSnapshot(test::syntheticSnapshot(1.0, 1));
    layOut(view);
    const SceneProjection &p = top ? view.topView() : view.sideView();
    const SceneProjection &other = top ? view.sideView() : view.topView();
    // Off centre, so a zoom about the centre would move the point.
    const QRectF rect(p.rect()->rect());
    const QPointF cursor(rect.left() + 0.3 * rect.width(), rect.top() + 0.7 * rect.height());
    const QPointF world = worldAt(p, cursor);
    const double before = metresPerPixel(p);
    wheel(view, cursor, notches);
    const double after = metresPerPixel(p);
    QVERIFY2(std::abs(after - before * std::pow(SceneNavigator::kZoomPerNotch, -notches)) < 1e-9 * before,
             qPrintable(QStringLiteral("%1 -> %2 m/px").arg(before).arg(after)));
    const QPointF stays = pixelOf(p, world);
    QVERIFY2(std::hypot(stays.x() - cursor.x(), stays.y() - cursor.y()) < 0.5,
             qPrintable(QStringLiteral("the point under the cursor moved to (%1, %2) from (%3, %4)")
                            .arg(stays.x()).arg(stays.y()).arg(cursor.x()).arg(cursor.y())));
    // Equal aspect and one scale for both views still.
    for (const SceneProjection *q : {&p, &other}) {
        const double sy = q->rect()->axis(QCPAxis::atLeft)->range().size() / q->rect()->height();
        QVERIFY(std::abs(metresPerPixel(*q) - after) < 1e-9 * after);
        QVERIFY(std::abs(sy - after) < 1e-9 * after);
    }
}

void TestSceneView::dragPans_data()
{
    QTest::addColumn<bool>("top");
    QTest::addColumn<int>("button");
    QTest::newRow("top view, left button") << true << static_cast<int>(Qt::LeftButton);
    QTest::newRow("side view, middle button") << false << static_cast<int>(Qt::MiddleButton);
}

void TestSceneView::dragPans()
{
    QFETCH(bool, top);
    QFETCH(int, button);
    const auto b = static_cast<Qt::MouseButton>(button);
    SceneView view;
    view.resize(700, 450);
    view.setSnapshot(test::syntheticSnapshot(1.0, 1));
    layOut(view);
    const SceneProjection &p = top ? view.topView() : view.sideView();
    const QPointF start = QRectF(p.rect()->rect()).center();
    const QPointF world = worldAt(p, start);
    const double scale = metresPerPixel(p);
    const QPointF drag(-63.0, 41.0);
    mouse(view, QEvent::MouseButtonPress, start, b, b);
    mouse(view, QEvent::MouseMove, start + 0.5 * drag, Qt::NoButton, b);
    mouse(view, QEvent::MouseMove, start + drag, Qt::NoButton, b);
    mouse(view, QEvent::MouseButtonRelease, start + drag, b, Qt::NoButton);
    layOut(view);
    // What was under the cursor went with it, by the dragged pixels, at the same scale.
    const QPointF moved = pixelOf(p, world);
    QVERIFY2(std::hypot(moved.x() - (start + drag).x(), moved.y() - (start + drag).y()) < 0.5,
             qPrintable(QStringLiteral("(%1, %2)").arg(moved.x()).arg(moved.y())));
    QCOMPARE(metresPerPixel(p), scale);
    // A move with no button held after the release pans no more.
    mouse(view, QEvent::MouseMove, start, Qt::NoButton, Qt::NoButton);
    layOut(view);
    const QPointF still = pixelOf(p, world);
    QVERIFY(std::hypot(still.x() - (start + drag).x(), still.y() - (start + drag).y()) < 0.5);
}

void TestSceneView::fitSwarmAndGeofence_data()
{
    QTest::addColumn<bool>("byKey");
    QTest::newRow("buttons") << false;
    QTest::newRow("keys F and G") << true;
}

void TestSceneView::fitSwarmAndGeofence()
{
    QFETCH(bool, byKey);
    SceneView view;
    view.resize(700, 450);
    const Eigen::AlignedBox3d fence(Eigen::Vector3d(-3.0, -3.0, 0.0), Eigen::Vector3d(3.0, 3.0, 2.5));
    view.setGeofence(fence);
    view.setSnapshot(test::syntheticSnapshot(4.0, 1));
    layOut(view);
    view.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&view));
    // Zoomed in far off to one side: no drone in sight.
    const QRectF topRect(view.topView().rect()->rect());
    wheel(view, topRect.topLeft() + QPointF(2, 2), 8);
    QVERIFY(!view.topView().rect()->axis(QCPAxis::atBottom)->range().contains(view.topView().dronePoint(0)->x()));

    auto *fitSwarm = view.findChild<QToolButton *>(QStringLiteral("sceneFitSwarmButton"));
    auto *fitFence = view.findChild<QToolButton *>(QStringLiteral("sceneFitGeofenceButton"));
    QVERIFY(fitSwarm && fitFence && fitSwarm->isVisible() && fitFence->isVisible());
    if (byKey)
        QTest::keyClick(&view, Qt::Key_F);
    else
        QTest::mouseClick(fitSwarm, Qt::LeftButton);
    layOut(view);
    // Every drone inside both views with a margin, and the swarm large: its 0.84 m diamond
    // spans a third of the top view's limiting side at least.
    verifyDronesInside(view, 20.0);
    const double swarmScale = metresPerPixel(view.topView());
    QVERIFY2(0.84 / swarmScale >= std::min(topRect.width(), topRect.height()) / 3.0, qPrintable(QString::number(swarmScale)));

    if (byKey)
        QTest::keyClick(&view, Qt::Key_G);
    else
        QTest::mouseClick(fitFence, Qt::LeftButton);
    layOut(view);
    for (const SceneProjection *p : {&view.topView(), &view.sideView()}) {
        const QPointF low = p->project(fence.min());
        const QPointF high = p->project(fence.max());
        QVERIFY(p->rect()->axis(QCPAxis::atBottom)->range().contains(low.x()));
        QVERIFY(p->rect()->axis(QCPAxis::atBottom)->range().contains(high.x()));
        QVERIFY(p->rect()->axis(QCPAxis::atLeft)->range().contains(low.y()));
        QVERIFY(p->rect()->axis(QCPAxis::atLeft)->range().contains(high.y()));
    }
    QVERIFY(metresPerPixel(view.topView()) > 2.0 * swarmScale);
}

void TestSceneView::namesOfClosePairsDoNotOverlap_data()
{
    QTest::addColumn<QSize>("size");
    QTest::addColumn<bool>("fence");
    QTest::newRow("1280x800 tab, swarm fit") << QSize(700, 450) << false;
    QTest::newRow("smallest tab, swarm fit") << QSize(680, 420) << false;
    QTest::newRow("1100x650, swarm fit") << QSize(1100, 650) << false;
    QTest::newRow("1280x800 tab, 6 m fence: 0.3 m is 15 px") << QSize(700, 450) << true;
}

void TestSceneView::namesOfClosePairsDoNotOverlap()
{
    QFETCH(QSize, size);
    QFETCH(bool, fence);
    SceneView view;
    view.resize(size);
    view.setDroneNames(test::syntheticNames());
    view.setGeofence(Eigen::AlignedBox3d(Eigen::Vector3d(-3.0, -3.0, 0.0), Eigen::Vector3d(3.0, 3.0, 2.5)));
    view.setSnapshot(closeSquare()); // the default fit: the first data frame the swarm
    if (fence)
        view.fitGeofence();
    layOut(view);
    // The side view sees the square's two rows one behind the other: two pairs of drones on the
    // same pixel, whose names must still keep apart.
    for (const SceneProjection *p : {&view.topView(), &view.sideView()}) {
        const QRectF rect(p->rect()->rect());
        std::vector<QRectF> boxes;
        for (int i = 0; i < 4; ++i) {
            const QRectF box = p->labels().paintedBox(i);
            QVERIFY(!box.isEmpty());
            QVERIFY2(rect.contains(box), "a name inside its view (else it is clipped)");
            for (int j = 0; j < 4; ++j) {
                const QPointF marker = pixelOf(*p, *p->dronePoint(j));
                QVERIFY2(!box.adjusted(-2, -2, 2, 2).contains(marker), "a name on a drone's marker");
            }
            for (const QRectF &other : boxes)
                QVERIFY2(!box.intersects(other), qPrintable(QStringLiteral("name %1 overlaps another").arg(i)));
            boxes.push_back(box);
        }
        // The pixels agree: what each name really paints lies in its box, and no two names
        // paint the same pixel.
        const QString prefix = p->plane() == SceneProjection::Plane::Top ? QStringLiteral("top.") : QStringLiteral("side.");
        std::vector<std::vector<QPoint>> ink;
        for (int i = 0; i < 4; ++i) {
            ink.push_back(inkOfName(view, prefix, i));
            QVERIFY2(ink.back().size() >= 20, qPrintable(QStringLiteral("name %1 paints %2 pixels").arg(i).arg(ink.back().size())));
            for (const QPoint &q : ink.back())
                QVERIFY2(boxes[static_cast<std::size_t>(i)].adjusted(-1, -1, 1, 1).contains(q), "a name paints outside its box");
        }
        for (int i = 0; i < 4; ++i) {
            for (int j = i + 1; j < 4; ++j) {
                for (const QPoint &q : ink[static_cast<std::size_t>(i)])
                    QVERIFY2(std::find(ink[static_cast<std::size_t>(j)].begin(), ink[static_cast<std::size_t>(j)].end(), q) == ink[static_cast<std::size_t>(j)].end(),
                             qPrintable(QStringLiteral("names %1 and %2 paint the same pixel").arg(i).arg(j)));
            }
        }
    }
}

void TestSceneView::fitsTheTabSizes_data()
{
    QTest::addColumn<QSize>("size");
    QTest::addColumn<bool>("scrolls"); // vertically: too short for both views
    QTest::newRow("smallest tab, 680x420") << QSize(680, 420) << false;
    QTest::newRow("1280x800 tab, 700x450") << QSize(700, 450) << false;
    QTest::newRow("1100x650") << QSize(1100, 650) << false;
    QTest::newRow("1920x1080 tab, 1300x830") << QSize(1300, 830) << false;
    QTest::newRow("1280x800 with wide docks, 720x340") << QSize(720, 340) << true;
    QTest::newRow("short, 700x280") << QSize(700, 280) << true;
    QTest::newRow("tall dock, 520x700: stacked") << QSize(520, 700) << false;
}

void TestSceneView::fitsTheTabSizes()
{
    // In a scroll area as the workspace tab has it: no horizontal scroll bar, and each view
    // keeps a data area it can be read in (the side view was a 50 px strip at 1280x800).
    QFETCH(QSize, size);
    QFETCH(bool, scrolls);
    QScrollArea scroll;
    scroll.setWidgetResizable(true);
    scroll.setFrameShape(QFrame::NoFrame);
    auto *view = new SceneView;
    scroll.setWidget(view);
    view->setDroneNames(test::syntheticNames());
    view->setFormation(test::syntheticFormation());
    view->setGeofence(Eigen::AlignedBox3d(Eigen::Vector3d(-3.0, -3.0, 0.0), Eigen::Vector3d(3.0, 3.0, 2.5)));
    view->setSnapshot(test::syntheticSnapshot(1.0, 1));
    // Wide first, as after a dock is closed, then the size under test: the view must shrink
    // back (a legend laid out for the wide view must not hold it wide).
    scroll.resize(1800, 900);
    scroll.show();
    layOut(*view);
    scroll.resize(size);
    for (int pass = 0; pass < 3; ++pass) // the arrangement and margins settle over two layouts
        layOut(*view);
    QVERIFY(!scroll.horizontalScrollBar()->isVisible());
    QVERIFY(view->width() <= scroll.viewport()->width());
    QCOMPARE(scroll.verticalScrollBar()->isVisible(), scrolls);
    if (scrolls) {
        // The wheel over a view zooms it and leaves the scroll area where it is.
        const int scrolled = scroll.verticalScrollBar()->value();
        const double scale = metresPerPixel(view->topView());
        wheel(*view, QRectF(view->topView().rect()->rect()).center(), -1);
        QCOMPARE(scroll.verticalScrollBar()->value(), scrolled);
        QVERIFY(metresPerPixel(view->topView()) > scale);
    }
    QVERIFY2(view->topView().rect()->height() >= SceneLayout::kMinTopHeight && view->topView().rect()->width() >= SceneLayout::kMinTopWidth,
             qPrintable(QStringLiteral("top view %1x%2").arg(view->topView().rect()->width()).arg(view->topView().rect()->height())));
    QVERIFY2(view->sideView().rect()->height() >= SceneLayout::kMinSideHeight,
             qPrintable(QStringLiteral("side view %1 px tall").arg(view->sideView().rect()->height())));
    // Nothing of the plot's layout is cut: the legend and the views end inside the widget
    // (QCustomPlot's rounding may put an outer rect's edge one pixel on).
    const QRect plot = view->plot()->rect().adjusted(0, 0, 1, 1);
    QVERIFY(plot.contains(view->plot()->legend->outerRect()));
    for (const SceneProjection *p : {&view->topView(), &view->sideView()})
        QVERIFY(plot.contains(p->rect()->outerRect()));
    auto *fitSwarm = view->findChild<QToolButton *>(QStringLiteral("sceneFitSwarmButton"));
    auto *fitFence = view->findChild<QToolButton *>(QStringLiteral("sceneFitGeofenceButton"));
    for (QToolButton *b : {fitSwarm, fitFence}) {
        QVERIFY(b->width() >= b->sizeHint().width());
        QVERIFY(view->rect().contains(QRect(b->mapTo(view, QPoint(0, 0)), b->size())));
    }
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
