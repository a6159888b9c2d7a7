// The five taxonomies of thesis §4.1 against references computed by hand for one measured swarm.

#include "FormationTestSupport.h"

#include "formation/FormationLeader.h"
#include "formation/LeaderReferenced.h"
#include "formation/NeighbourReferenced.h"
#include "formation/ReferenceGeneratorFactory.h"
#include "formation/UnitCentred.h"
#include "formation/VirtualStructure.h"

#include <QtTest>

#include <array>
#include <limits>
#include <numbers>

using namespace swarm::formation;

namespace {

constexpr double kTol = 1e-12;

// A diamond of side sqrt(2): front, left, back, right (drone i flies slot i).
Points diamondOffsets()
{
    return {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
}

// Measured states; centroid (0.1, 0.075, 1.0).
std::array<DroneState, 4> measuredSwarm()
{
    std::array<DroneState, 4> swarm;
    swarm[0] = {{1.1, 0.0, 1.0}, {0.1, 0.0, 0.0}, 0.0};
    swarm[1] = {{0.0, 1.2, 1.0}, {0.0, 0.2, 0.0}, 0.0};
    swarm[2] = {{-0.9, 0.1, 0.9}, {0.0, 0.0, -0.1}, 0.0};
    swarm[3] = {{0.2, -1.0, 1.1}, {0.1, 0.1, 0.0}, 0.0};
    return swarm;
}

MissionReference mission()
{
    MissionReference m;
    m.position = {0.5, 0.0, 1.0};
    m.velocity = {0.2, 0.0, 0.0};
    return m;
}

std::array<SlotReference, 4> run(const ReferenceGenerator &generator, const MissionReference &m)
{
    const std::array<DroneState, 4> swarm = measuredSwarm();
    std::array<SlotReference, 4> out;
    generator.references(swarm, m, out);
    return out;
}

} // namespace

class TestFormationTaxonomy : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void leaderReferenced();
    void leaderReferencedTurnsWithMissionHeading();
    void neighbourReferenced();
    void neighbourReferencedWeightsAndSeveralAnchors();
    void formationLeader();
    void formationLeaderWithStarGraphIsLeaderReferenced();
    void unitCentred_data();
    void unitCentred();
    void virtualStructure();
    void virtualStructureTurnsRigidly();
    void factoryBuildsEveryTaxonomy_data();
    void factoryBuildsEveryTaxonomy();
    void factoryAppliesSlotAssignment();
    void generatorsRejectBadInput();
};

void TestFormationTaxonomy::leaderReferenced()
{
    const auto generator = LeaderReferenced::create(diamondOffsets(), 0);
    QVERIFY(generator.ok());
    QCOMPARE(generator->taxonomy(), Taxonomy::LeaderReferenced);
    const auto out = run(*generator, mission());
    // The leader flies its slot around the mission point, p_m + o_0 (the slots were assigned
    // there); followers: leader's measured x0 = (1.1, 0, 1) + (o_i - o_0).
    FORMATION_COMPARE_VEC(out[0].position, Eigen::Vector3d(1.5, 0, 1), kTol);
    FORMATION_COMPARE_VEC(out[0].velocity, Eigen::Vector3d(0.2, 0, 0), kTol);
    FORMATION_COMPARE_VEC(out[1].position, Eigen::Vector3d(0.1, 1, 1), kTol);
    FORMATION_COMPARE_VEC(out[2].position, Eigen::Vector3d(-0.9, 0, 1), kTol);
    FORMATION_COMPARE_VEC(out[3].position, Eigen::Vector3d(0.1, -1, 1), kTol);
    for (int i = 1; i < 4; ++i)
        FORMATION_COMPARE_VEC(out[static_cast<std::size_t>(i)].velocity, Eigen::Vector3d(0.1, 0, 0),
                              kTol); // leader's measured velocity
}

void TestFormationTaxonomy::leaderReferencedTurnsWithMissionHeading()
{
    const auto generator = LeaderReferenced::create(diamondOffsets(), 0);
    QVERIFY(generator.ok());
    MissionReference m = mission();
    m.yaw = std::numbers::pi / 2;
    m.yawRate = 0.5;
    const auto out = run(*generator, m);
    // o_2 - o_0 = (-2, 0, 0) turned by 90 deg: (0, -2, 0); 0.5 e_z x (0, -2, 0) = (1, 0, 0).
    FORMATION_COMPARE_VEC(out[2].position, Eigen::Vector3d(1.1, -2, 1), kTol);
    FORMATION_COMPARE_VEC(out[2].velocity, Eigen::Vector3d(1.1, 0, 0), kTol);
    // The leader's slot o_0 = (1, 0, 0) turned too: p_m + (0, 1, 0), v_m + 0.5 e_z x (0, 1, 0).
    FORMATION_COMPARE_VEC(out[0].position, Eigen::Vector3d(0.5, 1, 1), kTol);
    FORMATION_COMPARE_VEC(out[0].velocity, Eigen::Vector3d(-0.3, 0, 0), kTol);
}

void TestFormationTaxonomy::neighbourReferenced()
{
    // 1 follows 0, 2 follows 1, 3 follows 0 and 2; drone 0 tracks the mission.
    const InteractionGraph graph(4, true, {{1, 0, 1.0}, {2, 1, 1.0}, {3, 0, 1.0}, {3, 2, 1.0}});
    const auto generator = NeighbourReferenced::create(diamondOffsets(), graph, {0});
    QVERIFY2(generator.ok(), qPrintable(generator.ok() ? QString() : generator.error().toString()));
    const auto out = run(*generator, mission());
    FORMATION_COMPARE_VEC(out[0].position, Eigen::Vector3d(1.5, 0, 1), kTol); // p_m + o_0
    FORMATION_COMPARE_VEC(out[0].velocity, Eigen::Vector3d(0.2, 0, 0), kTol);
    FORMATION_COMPARE_VEC(out[1].position, Eigen::Vector3d(0.1, 1, 1), kTol); // x0 + o1 - o0
    FORMATION_COMPARE_VEC(out[1].velocity, Eigen::Vector3d(0.1, 0, 0), kTol);
    FORMATION_COMPARE_VEC(out[2].position, Eigen::Vector3d(-1, 0.2, 1), kTol); // x1 + o2 - o1
    FORMATION_COMPARE_VEC(out[2].velocity, Eigen::Vector3d(0, 0.2, 0), kTol);
    // mean of x0 + o3 - o0 = (0.1, -1, 1) and x2 + o3 - o2 = (0.1, -0.9, 0.9)
    FORMATION_COMPARE_VEC(out[3].position, Eigen::Vector3d(0.1, -0.95, 0.95), kTol);
    FORMATION_COMPARE_VEC(out[3].velocity, Eigen::Vector3d(0.05, 0, -0.05), kTol);
}

void TestFormationTaxonomy::neighbourReferencedWeightsAndSeveralAnchors()
{
    const InteractionGraph weighted(4, true, {{1, 0, 1.0}, {2, 1, 1.0}, {3, 0, 1.0}, {3, 2, 3.0}});
    const auto one = NeighbourReferenced::create(diamondOffsets(), weighted, {0});
    QVERIFY(one.ok());
    // (1 * (0.1, -1, 1) + 3 * (0.1, -0.9, 0.9)) / 4
    FORMATION_COMPARE_VEC(run(*one, mission())[3].position, Eigen::Vector3d(0.1, -0.925, 0.925),
                          kTol);

    const InteractionGraph plain(4, true, {{1, 0, 1.0}, {2, 1, 1.0}, {3, 0, 1.0}, {3, 2, 1.0}});
    const auto two = NeighbourReferenced::create(diamondOffsets(), plain, {0, 3});
    QVERIFY(two.ok());
    // Drone 3 also counts the mission slot p_m + o_3 = (0.5, -1, 1) as a neighbour.
    FORMATION_COMPARE_VEC(run(*two, mission())[3].position,
                          Eigen::Vector3d(0.7 / 3, -2.9 / 3, 2.9 / 3), kTol);
}

void TestFormationTaxonomy::formationLeader()
{
    // Undirected path 0-1-2-3 with drone 0 the formation leader: it follows nobody.
    const auto generator = FormationLeader::create(diamondOffsets(), InteractionGraph::path(4), 0);
    QVERIFY2(generator.ok(), qPrintable(generator.ok() ? QString() : generator.error().toString()));
    QCOMPARE(generator->taxonomy(), Taxonomy::FormationLeader);
    const auto out = run(*generator, mission());
    FORMATION_COMPARE_VEC(out[0].position, Eigen::Vector3d(1.5, 0, 1), kTol); // its slot, p_m + o_0
    FORMATION_COMPARE_VEC(out[0].velocity, Eigen::Vector3d(0.2, 0, 0), kTol);
    // 1: mean of x0 + o1 - o0 = (0.1, 1, 1) and x2 + o1 - o2 = (0.1, 1.1, 0.9)
    FORMATION_COMPARE_VEC(out[1].position, Eigen::Vector3d(0.1, 1.05, 0.95), kTol);
    // 2: mean of x1 + o2 - o1 = (-1, 0.2, 1) and x3 + o2 - o3 = (-0.8, 0, 1.1)
    FORMATION_COMPARE_VEC(out[2].position, Eigen::Vector3d(-0.9, 0.1, 1.05), kTol);
    // 3: x2 + o3 - o2
    FORMATION_COMPARE_VEC(out[3].position, Eigen::Vector3d(0.1, -0.9, 0.9), kTol);
    FORMATION_COMPARE_VEC(out[3].velocity, Eigen::Vector3d(0, 0, -0.1), kTol);
}

void TestFormationTaxonomy::formationLeaderWithStarGraphIsLeaderReferenced()
{
    MissionReference m = mission();
    m.yaw = 0.3;
    m.yawRate = -0.2;
    for (int leader = 0; leader < 4; ++leader) {
        const auto star =
            FormationLeader::create(diamondOffsets(), InteractionGraph::star(4, leader), leader);
        const auto direct = LeaderReferenced::create(diamondOffsets(), leader);
        QVERIFY(star.ok() && direct.ok());
        const auto a = run(*star, m);
        const auto b = run(*direct, m);
        for (std::size_t i = 0; i < 4; ++i) {
            FORMATION_COMPARE_VEC(a[i].position, b[i].position, kTol);
            FORMATION_COMPARE_VEC(a[i].velocity, b[i].velocity, kTol);
        }
    }
}

void TestFormationTaxonomy::unitCentred_data()
{
    QTest::addColumn<double>("maxLead");
    QTest::addColumn<Eigen::Vector3d>("centre");
    // Mission (0.4, 0.475, 1) is (0.3, 0.4, 0) = 0.5 m from the measured centroid (0.1, 0.075, 1).
    QTest::newRow("within-lead") << 1.0 << Eigen::Vector3d(0.4, 0.475, 1.0);
    QTest::newRow("lead-limited") << 0.25 << Eigen::Vector3d(0.25, 0.275, 1.0);
    QTest::newRow("unlimited") << std::numeric_limits<double>::infinity()
                               << Eigen::Vector3d(0.4, 0.475, 1.0);
}

void TestFormationTaxonomy::unitCentred()
{
    QFETCH(double, maxLead);
    QFETCH(Eigen::Vector3d, centre);
    // Offsets deliberately not centred: the generator takes them relative to their centroid.
    Points offsets = diamondOffsets();
    for (Eigen::Vector3d &o : offsets)
        o += Eigen::Vector3d(3, -2, 0.5);
    const auto generator = UnitCentred::create(offsets, maxLead);
    QVERIFY(generator.ok());
    MissionReference m = mission();
    m.position = {0.4, 0.475, 1.0};
    const auto out = run(*generator, m);
    const Points centred = diamondOffsets();
    for (std::size_t i = 0; i < 4; ++i) {
        FORMATION_COMPARE_VEC(out[i].position, centre + centred[i], kTol);
        FORMATION_COMPARE_VEC(out[i].velocity, Eigen::Vector3d(0.2, 0, 0), kTol);
    }
}

void TestFormationTaxonomy::virtualStructure()
{
    const auto generator = VirtualStructure::create(diamondOffsets());
    QVERIFY(generator.ok());
    const auto out = run(*generator, mission());
    const Points expected{{1.5, 0, 1}, {0.5, 1, 1}, {-0.5, 0, 1}, {0.5, -1, 1}};
    for (std::size_t i = 0; i < 4; ++i) {
        FORMATION_COMPARE_VEC(out[i].position, expected[i], kTol);
        FORMATION_COMPARE_VEC(out[i].velocity, Eigen::Vector3d(0.2, 0, 0), kTol);
    }
}

void TestFormationTaxonomy::virtualStructureTurnsRigidly()
{
    const auto generator = VirtualStructure::create(diamondOffsets());
    QVERIFY(generator.ok());
    MissionReference m = mission();
    m.yaw = std::numbers::pi / 2;
    m.yawRate = 0.5;
    const auto out = run(*generator, m);
    // o_0 = (1,0,0) -> (0,1,0); v = v_m + 0.5 e_z x (0,1,0) = (0.2,0,0) + (-0.5,0,0).
    FORMATION_COMPARE_VEC(out[0].position, Eigen::Vector3d(0.5, 1, 1), kTol);
    FORMATION_COMPARE_VEC(out[0].velocity, Eigen::Vector3d(-0.3, 0, 0), kTol);
    // o_1 = (0,1,0) -> (-1,0,0); v = (0.2,0,0) + 0.5 e_z x (-1,0,0) = (0.2,-0.5,0).
    FORMATION_COMPARE_VEC(out[1].position, Eigen::Vector3d(-0.5, 0, 1), kTol);
    FORMATION_COMPARE_VEC(out[1].velocity, Eigen::Vector3d(0.2, -0.5, 0), kTol);
    // The slots stay rigid: pairwise distances unchanged.
    Points positions;
    for (const SlotReference &r : out)
        positions.push_back(r.position);
    FORMATION_COMPARE_NEAR(formationtest::minimumPairwiseDistance(positions), std::sqrt(2.0), kTol);
}

void TestFormationTaxonomy::factoryBuildsEveryTaxonomy_data()
{
    QTest::addColumn<int>("taxonomy");
    QTest::addColumn<Eigen::Vector3d>("drone1");
    // Diamond of side 1 via the factory (front, right, left, back; a = 1/sqrt 2), drone 0 leads.
    const double a = 1.0 / std::numbers::sqrt2;
    const Eigen::Vector3d x0(1.1, 0.0, 1.0);
    QTest::newRow("leader") << static_cast<int>(Taxonomy::LeaderReferenced)
                            << Eigen::Vector3d(x0 + Eigen::Vector3d(-a, -a, 0));
    QTest::newRow("neighbour") << static_cast<int>(Taxonomy::NeighbourReferenced)
                               << Eigen::Vector3d(x0 + Eigen::Vector3d(-a, -a, 0));
    QTest::newRow("formation-leader") << static_cast<int>(Taxonomy::FormationLeader)
                                      << Eigen::Vector3d(x0 + Eigen::Vector3d(-a, -a, 0));
    QTest::newRow("unit-centred") << static_cast<int>(Taxonomy::UnitCentred)
                                  << Eigen::Vector3d(0.5, -a, 1.0);
    QTest::newRow("virtual") << static_cast<int>(Taxonomy::VirtualStructure)
                             << Eigen::Vector3d(0.5, -a, 1.0);
}

void TestFormationTaxonomy::factoryBuildsEveryTaxonomy()
{
    QFETCH(int, taxonomy);
    QFETCH(Eigen::Vector3d, drone1);
    FormationSpec spec;
    spec.shape = Shape::builtIn(ShapeKind::Diamond, 1.0);
    spec.taxonomy = static_cast<Taxonomy>(taxonomy);
    spec.leader = 0;
    spec.graph = InteractionGraph::star(4, 0);
    spec.anchors = {0};
    const auto generator = ReferenceGeneratorFactory::create(spec, 4);
    QVERIFY2(generator.ok(), qPrintable(generator.ok() ? QString() : generator.error().toString()));
    QCOMPARE((*generator)->taxonomy(), spec.taxonomy);
    QCOMPARE((*generator)->droneCount(), 4);
    const auto out = run(**generator, mission());
    FORMATION_COMPARE_VEC(out[1].position, drone1, kTol);
}

void TestFormationTaxonomy::factoryAppliesSlotAssignment()
{
    FormationSpec spec;
    spec.shape = Shape::builtIn(ShapeKind::Line, 1.0); // slots y = +1, 0, -1
    spec.taxonomy = Taxonomy::VirtualStructure;
    const std::array<int, 3> slotOfDrone{2, 0, 1};
    const auto generator = ReferenceGeneratorFactory::create(spec, 3, slotOfDrone);
    QVERIFY(generator.ok());
    const std::array<DroneState, 3> swarm{};
    std::array<SlotReference, 3> out;
    (*generator)->references(swarm, MissionReference::hover({0, 0, 1}), out);
    FORMATION_COMPARE_VEC(out[0].position, Eigen::Vector3d(0, -1, 1), kTol);
    FORMATION_COMPARE_VEC(out[1].position, Eigen::Vector3d(0, 1, 1), kTol);
    FORMATION_COMPARE_VEC(out[2].position, Eigen::Vector3d(0, 0, 1), kTol);

    const std::array<int, 3> duplicate{0, 0, 1};
    const auto bad = ReferenceGeneratorFactory::create(spec, 3, duplicate);
    QVERIFY(!bad.ok());
    QCOMPARE(bad.error().where, QStringLiteral("formation.assignment[1]"));
}

void TestFormationTaxonomy::generatorsRejectBadInput()
{
    const auto noLeader = LeaderReferenced::create(diamondOffsets(), 4);
    QVERIFY(!noLeader.ok());
    QCOMPARE(noLeader.error().where, QStringLiteral("formation.leader"));

    const auto empty = VirtualStructure::create({});
    QVERIFY(!empty.ok());
    QCOMPARE(empty.error().where, QStringLiteral("formation.slots"));

    const auto badLead = UnitCentred::create(diamondOffsets(), 0.0);
    QVERIFY(!badLead.ok());
    QCOMPARE(badLead.error().where, QStringLiteral("formation.maxLead"));

    // Drones 2 and 3 only follow each other: cut off from the leader.
    const InteractionGraph split(4, false, {{0, 1, 1.0}, {2, 3, 1.0}});
    const auto cutOff = FormationLeader::create(diamondOffsets(), split, 0);
    QVERIFY(!cutOff.ok());
    QCOMPARE(cutOff.error().where, QStringLiteral("formation.graph"));
    QVERIFY2(cutOff.error().what.contains(QStringLiteral("disconnected")),
             qPrintable(cutOff.error().what));
    QVERIFY(cutOff.error().what.contains(QStringLiteral("2, 3")));
}

QTEST_GUILESS_MAIN(TestFormationTaxonomy)
#include "tst_formation_taxonomy.moc"
