// Slot assignment: the Hungarian solver against brute force over all permutations, the
// lexicographic tie rule, and the symmetric crossing that deadlocks the MPC (docs/controller.md, 5.).

#include "FormationTestSupport.h"

#include "formation/AssignmentSolver.h"
#include "formation/SlotAssigner.h"

#include <QtTest>

#include <algorithm>
#include <array>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>

using namespace swarm::formation;

namespace {

struct BruteForce
{
    double best = std::numeric_limits<double>::infinity();
    std::vector<int> firstBest; ///< lexicographically smallest optimal row -> column map
    int optimalCount = 0;       ///< distinct optimal maps (within the tolerance)
};

/// Every injective row -> column map, in lexicographic order.
BruteForce bruteForce(const Eigen::MatrixXd &cost, double tolerance)
{
    const int rows = static_cast<int>(cost.rows());
    std::vector<int> columns(static_cast<std::size_t>(cost.cols()));
    std::iota(columns.begin(), columns.end(), 0);
    std::vector<std::vector<int>> seen;
    std::vector<std::pair<double, std::vector<int>>> all;
    do {
        std::vector<int> map(columns.begin(), columns.begin() + rows);
        if (!seen.empty() && seen.back() == map)
            continue; // the same prefix again (rectangular case)
        seen.push_back(map);
        all.emplace_back(AssignmentSolver::totalCost(cost, map), map);
    } while (std::next_permutation(columns.begin(), columns.end()));
    BruteForce result;
    for (const auto &[total, map] : all)
        result.best = std::min(result.best, total);
    for (const auto &[total, map] : all) {
        if (total <= result.best + tolerance) {
            if (result.optimalCount++ == 0)
                result.firstBest = map;
        }
    }
    return result;
}

/// Orientation of the turn a -> b -> c in the xy plane.
double cross(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c)
{
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

bool onSegment(const Eigen::Vector3d &p, const Eigen::Vector3d &q, const Eigen::Vector3d &r)
{
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x())
           && std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
}

/// Whether the planar segments p1p2 and q1q2 share a point (touching counts).
bool segmentsIntersect(const Eigen::Vector3d &p1, const Eigen::Vector3d &p2,
                       const Eigen::Vector3d &q1, const Eigen::Vector3d &q2)
{
    const double d1 = cross(q1, q2, p1);
    const double d2 = cross(q1, q2, p2);
    const double d3 = cross(p1, p2, q1);
    const double d4 = cross(p1, p2, q2);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
        return true;
    return (d1 == 0 && onSegment(q1, q2, p1)) || (d2 == 0 && onSegment(q1, q2, p2))
           || (d3 == 0 && onSegment(p1, p2, q1)) || (d4 == 0 && onSegment(p1, p2, q2));
}

int crossingPairs(const Points &drones, const Points &targets, const std::vector<int> &slotOfDrone)
{
    int crossings = 0;
    for (std::size_t i = 0; i < drones.size(); ++i) {
        for (std::size_t j = i + 1; j < drones.size(); ++j) {
            if (segmentsIntersect(drones[i], targets[static_cast<std::size_t>(slotOfDrone[i])],
                                  drones[j], targets[static_cast<std::size_t>(slotOfDrone[j])]))
                ++crossings;
        }
    }
    return crossings;
}

// Four drones on the corners of a 2 m square, and the diamond they are to form (the same square
// turned 45 deg): each drone has two equally near slots. Slots are listed out of angular order so
// that neither optimum is the identity.
Points squareCorners()
{
    return {{1, 1, 1}, {-1, 1, 1}, {-1, -1, 1}, {1, -1, 1}};
}

Points diamondSlots()
{
    const double r = std::numbers::sqrt2;
    return {{0, r, 1}, {-r, 0, 1}, {r, 0, 1}, {0, -r, 1}};
}

} // namespace

class TestFormationAssignment : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void hungarianMatchesBruteForce_data();
    void hungarianMatchesBruteForce();
    void tiesGoToLexicographicallySmallest_data();
    void tiesGoToLexicographicallySmallest();
    void spareSlots();
    void rejectsBadCosts();
    void symmetricSquareToDiamond();
    void antipodalSwapNeedsNoCrossing();
    void optimalPathsNeverCross_data();
    void optimalPathsNeverCross();
    void squaredDistanceMayCross();
    void reassignKeepsCurrentWithinHysteresis();
};

void TestFormationAssignment::hungarianMatchesBruteForce_data()
{
    QTest::addColumn<unsigned>("seed");
    for (unsigned seed = 1; seed <= 8; ++seed)
        QTest::addRow("seed-%u", seed) << seed;
}

void TestFormationAssignment::hungarianMatchesBruteForce()
{
    QFETCH(unsigned, seed);
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> uniform(0.0, 10.0);
    Eigen::MatrixXd cost(6, 6);
    for (Eigen::Index i = 0; i < 6; ++i) {
        for (Eigen::Index j = 0; j < 6; ++j)
            cost(i, j) = uniform(random);
    }
    const auto solved = AssignmentSolver::solve(cost);
    QVERIFY(solved.ok());
    const BruteForce expected = bruteForce(cost, 1e-9);
    QCOMPARE(expected.optimalCount, 1); // continuous random costs: a unique optimum
    FORMATION_COMPARE_NEAR(solved->totalCost, expected.best, 1e-9);
    QCOMPARE(solved->columnOfRow, expected.firstBest);
}

void TestFormationAssignment::tiesGoToLexicographicallySmallest_data()
{
    QTest::addColumn<unsigned>("seed");
    QTest::addColumn<int>("n");
    for (unsigned seed = 1; seed <= 6; ++seed)
        QTest::addRow("6x6-seed-%u", seed) << seed << 6;
    for (unsigned seed = 11; seed <= 13; ++seed)
        QTest::addRow("8x8-seed-%u", seed) << seed << 8;
}

void TestFormationAssignment::tiesGoToLexicographicallySmallest()
{
    // Costs from {0, 1, 2}, with column 1 a copy of column 0 (two identical slots), so there are
    // always several optimal assignments; the rule must pick the one brute force finds first in
    // lexicographic order.
    QFETCH(unsigned, seed);
    QFETCH(int, n);
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> small(0, 2);
    Eigen::MatrixXd cost(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
        for (Eigen::Index j = 0; j < n; ++j)
            cost(i, j) = small(random);
    }
    cost.col(1) = cost.col(0);
    const auto solved = AssignmentSolver::solve(cost);
    QVERIFY(solved.ok());
    const BruteForce expected = bruteForce(cost, 0.5);
    QVERIFY(expected.optimalCount > 1);
    QCOMPARE(solved->totalCost, expected.best);
    QCOMPARE(solved->columnOfRow, expected.firstBest);
}

void TestFormationAssignment::spareSlots()
{
    std::mt19937 random(42);
    std::uniform_real_distribution<double> uniform(0.0, 5.0);
    Eigen::MatrixXd cost(3, 5);
    for (Eigen::Index i = 0; i < 3; ++i) {
        for (Eigen::Index j = 0; j < 5; ++j)
            cost(i, j) = uniform(random);
    }
    const auto solved = AssignmentSolver::solve(cost);
    QVERIFY(solved.ok());
    const BruteForce expected = bruteForce(cost, 1e-9);
    FORMATION_COMPARE_NEAR(solved->totalCost, expected.best, 1e-9);
    QCOMPARE(solved->columnOfRow, expected.firstBest);

    // All-equal costs: drone i takes slot i.
    const auto flat = AssignmentSolver::solve(Eigen::MatrixXd::Constant(3, 5, 2.0));
    QVERIFY(flat.ok());
    QCOMPARE(flat->columnOfRow, (std::vector<int>{0, 1, 2}));
}

void TestFormationAssignment::rejectsBadCosts()
{
    Eigen::MatrixXd cost = Eigen::MatrixXd::Ones(3, 3);
    cost(1, 2) = std::numeric_limits<double>::quiet_NaN();
    const auto nan = AssignmentSolver::solve(cost);
    QVERIFY(!nan.ok());
    QCOMPARE(nan.error().where, QStringLiteral("assignment.cost(1, 2)"));

    const auto tooFewSlots = AssignmentSolver::solve(Eigen::MatrixXd::Ones(4, 3));
    QVERIFY(!tooFewSlots.ok());
    QCOMPARE(tooFewSlots.error().where, QStringLiteral("assignment.cost"));
    QVERIFY(tooFewSlots.error().what.contains(QStringLiteral("4 drones but only 3 slots")));

    Points drones = squareCorners();
    drones[0].x() = std::numeric_limits<double>::infinity();
    const auto badDrone = SlotAssigner::assign(drones, diamondSlots());
    QVERIFY(!badDrone.ok());
    QCOMPARE(badDrone.error().where, QStringLiteral("assignment.drones[0]"));

    QVERIFY(AssignmentSolver::solve(Eigen::MatrixXd(0, 0)).ok());
}

void TestFormationAssignment::symmetricSquareToDiamond()
{
    const Points drones = squareCorners();
    const Points targets = diamondSlots();
    const Eigen::MatrixXd cost = SlotAssigner::costMatrix(drones, targets);

    // Exactly two optima, mirror images: all a quarter turn one way ([2, 0, 1, 3]) or the other
    // ([0, 1, 3, 2]). The index rule takes the lexicographically smaller one.
    const BruteForce expected = bruteForce(cost, 1e-9);
    QCOMPARE(expected.optimalCount, 2);
    FORMATION_COMPARE_NEAR(AssignmentSolver::totalCost(cost, {2, 0, 1, 3}), expected.best, 1e-12);
    FORMATION_COMPARE_NEAR(AssignmentSolver::totalCost(cost, {0, 1, 3, 2}), expected.best, 1e-12);
    const std::vector<int> chosen{0, 1, 3, 2};

    const auto assigned = SlotAssigner::assign(drones, targets);
    QVERIFY(assigned.ok());
    QCOMPARE(*assigned, chosen);
    QCOMPARE(crossingPairs(drones, targets, *assigned), 0);

    // Deterministic: repeated calls, and measurement noise far below the tie tolerance, never flip
    // to the mirror image.
    for (unsigned seed = 1; seed <= 20; ++seed) {
        std::mt19937 random(seed);
        std::uniform_real_distribution<double> noise(-1e-8, 1e-8);
        Points noisy = drones;
        for (Eigen::Vector3d &p : noisy)
            p += Eigen::Vector3d(noise(random), noise(random), noise(random));
        const auto again = SlotAssigner::assign(noisy, targets);
        QVERIFY(again.ok());
        QCOMPARE(*again, chosen);
    }

    // The same geometry labelled the other way round still gets one answer, by the same rule.
    const Points reversed(drones.rbegin(), drones.rend());
    const auto relabelled = SlotAssigner::assign(reversed, targets);
    QVERIFY(relabelled.ok());
    QCOMPARE(*relabelled, bruteForce(SlotAssigner::costMatrix(reversed, targets), 1e-9).firstBest);
    QCOMPARE(crossingPairs(reversed, targets, *relabelled), 0);
}

void TestFormationAssignment::antipodalSwapNeedsNoCrossing()
{
    // The formation asks for the corners again but listed so that slot i is drone i's opposite
    // corner: flown naively (drone i -> slot i) all four paths meet at the centre, the symmetric
    // deadlock. The assignment keeps everybody where it is.
    const Points drones = squareCorners();
    const Points targets{{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};
    QCOMPARE(crossingPairs(drones, targets, {0, 1, 2, 3}), 6);
    const auto assigned = SlotAssigner::assign(drones, targets);
    QVERIFY(assigned.ok());
    QCOMPARE(*assigned, (std::vector<int>{2, 3, 0, 1}));
    FORMATION_COMPARE_NEAR(
        AssignmentSolver::totalCost(SlotAssigner::costMatrix(drones, targets), *assigned), 0.0,
        0.0);
}

void TestFormationAssignment::optimalPathsNeverCross_data()
{
    QTest::addColumn<unsigned>("seed");
    for (unsigned seed = 100; seed < 110; ++seed)
        QTest::addRow("seed-%u", seed) << seed;
}

void TestFormationAssignment::optimalPathsNeverCross()
{
    QFETCH(unsigned, seed);
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> uniform(-2.0, 2.0);
    Points drones;
    Points targets;
    for (int i = 0; i < 8; ++i) {
        drones.emplace_back(uniform(random), uniform(random), 1.0);
        targets.emplace_back(uniform(random), uniform(random), 1.0);
    }
    const auto assigned = SlotAssigner::assign(drones, targets, AssignmentMetric::Distance);
    QVERIFY(assigned.ok());
    QCOMPARE(crossingPairs(drones, targets, *assigned), 0);
}

void TestFormationAssignment::squaredDistanceMayCross()
{
    // Drone a starts 10 m behind the point p = 0 and stops 1 m past it; drone b starts 1 m behind p
    // on a line 0.1 rad off and goes 10 m past it. Sum of squares prefers these crossing paths,
    // the sum of distances swaps the goals and the paths do not cross.
    const double c = std::cos(0.1);
    const double s = std::sin(0.1);
    const Points drones{{-10, 0, 1}, {-c, -s, 1}};
    const Points targets{{1, 0, 1}, {10 * c, 10 * s, 1}};
    const auto squared = SlotAssigner::assign(drones, targets, AssignmentMetric::SquaredDistance);
    QVERIFY(squared.ok());
    QCOMPARE(*squared, (std::vector<int>{0, 1}));
    QCOMPARE(crossingPairs(drones, targets, *squared), 1);
    const auto plain = SlotAssigner::assign(drones, targets, AssignmentMetric::Distance);
    QVERIFY(plain.ok());
    QCOMPARE(*plain, (std::vector<int>{1, 0}));
    QCOMPARE(crossingPairs(drones, targets, *plain), 0);
}

void TestFormationAssignment::reassignKeepsCurrentWithinHysteresis()
{
    const Points drones{{0, 0, 1}, {1, 0, 1}};
    const Points targets{{0.45, 0.1, 1}, {0.55, -0.1, 1}};
    // Optimal [0, 1] costs 2 sqrt(0.2125) = 0.92195; [1, 0] costs 2 sqrt(0.3125) = 1.11803.
    const std::array<int, 2> current{1, 0};
    const auto kept = SlotAssigner::reassign(current, drones, targets, 0.3);
    QVERIFY(kept.ok());
    QCOMPARE(*kept, (std::vector<int>{1, 0}));
    const auto changed = SlotAssigner::reassign(current, drones, targets, 0.1);
    QVERIFY(changed.ok());
    QCOMPARE(*changed, (std::vector<int>{0, 1}));
    const std::array<int, 2> invalid{1, 1};
    const auto repaired = SlotAssigner::reassign(invalid, drones, targets, 10.0);
    QVERIFY(repaired.ok());
    QCOMPARE(*repaired, (std::vector<int>{0, 1}));
}

QTEST_GUILESS_MAIN(TestFormationAssignment)
#include "tst_formation_assignment.moc"
