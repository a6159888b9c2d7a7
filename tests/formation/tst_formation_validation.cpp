// Validation messages: each names the field (Error.where) and says what was wrong.

#include "FormationTestSupport.h"

#include "formation/FormationValidator.h"
#include "formation/ReferenceGeneratorFactory.h"
#include "formation/Taxonomy.h"

#include <QtTest>

#include <array>
#include <limits>

using namespace swarm::formation;

class TestFormationValidation : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void slotsCloserThanCollisionRadius();
    void nonFiniteSlot();
    void tooFewDronesForShape();
    void leaderNotInSwarm();
    void leaderNameNotInSwarm();
    void disconnectedNeighbourGraph();
    void neighbourGraphNeedsAnAnchor();
    void factoryReportsUnderContext_data();
    void factoryReportsUnderContext();
    void taxonomyNames();
};

void TestFormationValidation::slotsCloserThanCollisionRadius()
{
    const Points points{{0, 0, 1}, {1, 0, 1}, {0.1, 0, 1}};
    const auto status = FormationValidator::checkSeparation(points, 0.25);
    QVERIFY(!status.ok());
    QCOMPARE(status.error().where, QStringLiteral("formation.slots[2]"));
    QCOMPARE(
        status.error().what,
        QStringLiteral("slot 2 is 0.100 m from slot 0, closer than the collision radius 0.250 m"));
    QVERIFY(FormationValidator::checkSeparation(points, 0.1).ok()); // exactly the radius is fine

    const auto badRadius = FormationValidator::checkSeparation(points, -1.0);
    QVERIFY(!badRadius.ok());
    QCOMPARE(badRadius.error().where, QStringLiteral("controller.problem.collisionRadius"));
}

void TestFormationValidation::nonFiniteSlot()
{
    const Points points{{0, 0, 1}, {std::numeric_limits<double>::quiet_NaN(), 0, 1}};
    const auto status = FormationValidator::checkFinite(points);
    QVERIFY(!status.ok());
    QCOMPARE(status.error().where, QStringLiteral("formation.slots[1]"));
    QVERIFY2(status.error().what.contains(QStringLiteral("finite")),
             qPrintable(status.error().what));
    QVERIFY(!FormationValidator::checkSeparation(points, 0.25).ok());
}

void TestFormationValidation::tooFewDronesForShape()
{
    FormationSpec spec;
    spec.shape = Shape::builtIn(ShapeKind::Diamond, 0.5);
    const auto generator = ReferenceGeneratorFactory::create(spec, 3);
    QVERIFY(!generator.ok());
    QCOMPARE(generator.error().where, QStringLiteral("formation.shape"));
    QCOMPARE(
        generator.error().what,
        QStringLiteral("a diamond admits n = k*k with k >= 2 (4, 9, 16, ...) drones, the swarm "
                       "has 3"));
}

void TestFormationValidation::leaderNotInSwarm()
{
    const auto status = FormationValidator::checkLeader(5, 4);
    QVERIFY(!status.ok());
    QCOMPARE(status.error().where, QStringLiteral("formation.leader"));
    QCOMPARE(status.error().what, QStringLiteral("drone 5 is not in the swarm (drones 0..3)"));
    QVERIFY(!FormationValidator::checkLeader(-1, 4).ok());
    QVERIFY(FormationValidator::checkLeader(3, 4).ok());
}

void TestFormationValidation::leaderNameNotInSwarm()
{
    const std::array<QString, 3> swarm{QStringLiteral("cf1"), QStringLiteral("cf2"),
                                       QStringLiteral("cf3")};
    const auto found = FormationValidator::resolveDrone(QStringLiteral("cf2"), swarm,
                                                        QStringLiteral("formation.leader"));
    QVERIFY(found.ok());
    QCOMPARE(*found, 1);
    const auto missing = FormationValidator::resolveDrone(QStringLiteral("cf9"), swarm,
                                                          QStringLiteral("formation.leader"));
    QVERIFY(!missing.ok());
    QCOMPARE(missing.error().toString(),
             QStringLiteral("formation.leader: 'cf9' is not in the swarm (cf1, cf2, cf3)"));
}

void TestFormationValidation::disconnectedNeighbourGraph()
{
    // 0 <- 1, and 2 <-> 3 among themselves: 2 and 3 never reach the anchor 0.
    const InteractionGraph graph(4, true, {{1, 0, 1.0}, {2, 3, 1.0}, {3, 2, 1.0}});
    const std::array<int, 1> anchors{0};
    const auto status = FormationValidator::checkFollowGraph(graph, anchors, 4);
    QVERIFY(!status.ok());
    QCOMPARE(status.error().where, QStringLiteral("formation.graph"));
    QCOMPARE(status.error().what,
             QStringLiteral("is disconnected: no chain of neighbours links drones 2, 3 to an "
                            "anchored drone (0)"));

    const InteractionGraph lonely(3, true, {{1, 0, 1.0}});
    const auto isolated = FormationValidator::checkFollowGraph(lonely, anchors, 3);
    QVERIFY(!isolated.ok());
    QCOMPARE(isolated.error().what,
             QStringLiteral("drone 2 follows nobody and tracks no mission reference"));

    const auto wrongSize = FormationValidator::checkFollowGraph(lonely, anchors, 4);
    QVERIFY(!wrongSize.ok());
    QVERIFY(wrongSize.error().what.contains(QStringLiteral("3 nodes")));
}

void TestFormationValidation::neighbourGraphNeedsAnAnchor()
{
    const InteractionGraph graph = InteractionGraph::path(3);
    const auto none = FormationValidator::checkFollowGraph(graph, {}, 3);
    QVERIFY(!none.ok());
    QCOMPARE(none.error().where, QStringLiteral("formation.anchors"));
    const std::array<int, 2> anchors{0, 7};
    const auto outside = FormationValidator::checkFollowGraph(graph, anchors, 3);
    QVERIFY(!outside.ok());
    QCOMPARE(outside.error().where, QStringLiteral("formation.anchors[1]"));
}

void TestFormationValidation::factoryReportsUnderContext_data()
{
    QTest::addColumn<int>("taxonomy");
    QTest::addColumn<double>("spacing");
    QTest::addColumn<int>("leader");
    QTest::addColumn<QString>("where");
    QTest::newRow("too-close") << static_cast<int>(Taxonomy::VirtualStructure) << 0.2 << 0
                               << QStringLiteral("mission.formations[0].slots[1]");
    QTest::newRow("bad-leader") << static_cast<int>(Taxonomy::LeaderReferenced) << 0.5 << 9
                                << QStringLiteral("mission.formations[0].leader");
    QTest::newRow("bad-formation-leader") << static_cast<int>(Taxonomy::FormationLeader) << 0.5
                                          << -2 << QStringLiteral("mission.formations[0].leader");
    QTest::newRow("no-graph") << static_cast<int>(Taxonomy::NeighbourReferenced) << 0.5 << 0
                              << QStringLiteral("mission.formations[0].graph");
}

void TestFormationValidation::factoryReportsUnderContext()
{
    QFETCH(int, taxonomy);
    QFETCH(double, spacing);
    QFETCH(int, leader);
    QFETCH(QString, where);
    FormationSpec spec;
    spec.shape = Shape::builtIn(ShapeKind::Square, spacing);
    spec.taxonomy = static_cast<Taxonomy>(taxonomy);
    spec.leader = leader;
    spec.anchors = {0};
    spec.collisionRadius = 0.25;
    const auto generator =
        ReferenceGeneratorFactory::create(spec, 4, {}, QStringLiteral("mission.formations[0]"));
    QVERIFY(!generator.ok());
    QCOMPARE(generator.error().where, where);
}

void TestFormationValidation::taxonomyNames()
{
    for (const Taxonomy t :
         {Taxonomy::LeaderReferenced, Taxonomy::NeighbourReferenced, Taxonomy::FormationLeader,
          Taxonomy::UnitCentred, Taxonomy::VirtualStructure})
        QCOMPARE(taxonomyFromName(taxonomyName(t)), std::optional<Taxonomy>(t));
    QCOMPARE(taxonomyFromName(QStringLiteral("Neighbor_Referenced")),
             std::optional<Taxonomy>(Taxonomy::NeighbourReferenced));
    QCOMPARE(taxonomyFromName(QStringLiteral("unit-centered")),
             std::optional<Taxonomy>(Taxonomy::UnitCentred));
    QVERIFY(!taxonomyFromName(QStringLiteral("flock")).has_value());
}

QTEST_GUILESS_MAIN(TestFormationValidation)
#include "tst_formation_validation.moc"
