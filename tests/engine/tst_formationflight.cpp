#include "FormationFlight.h"

#include "formation/Shape.h"

#include <QtTest>

#include <cmath>

using namespace swarm;
using namespace swarm::testsupport;

namespace {

std::vector<Eigen::Vector3d> lineAlongX(int n, double spacing)
{
    std::vector<Eigen::Vector3d> out;
    for (int i = 0; i < n; ++i)
        out.emplace_back(spacing * i, 0.0, 0.0);
    return out;
}

std::vector<Eigen::Vector3d> shapeOffsets(formation::ShapeKind kind, int n, double spacing)
{
    return formation::Shape::builtIn(kind, spacing).slotOffsets(n).value();
}

void report(const char *name, const FlightFigures &f)
{
    qInfo("%s: time to formation %.2f s, mean deviation %.1f mm, max %.1f mm, min distance %.3f m, "
          "rejected %llu, untrusted %llu",
        name, f.timeToFormation, f.meanDeviationAfter * 1000, f.maxDeviationAfter * 1000, f.minPairDistance,
        static_cast<unsigned long long>(f.rejected), static_cast<unsigned long long>(f.untrusted));
}

} // namespace

/// Closed-loop formation flights in the simulator with the real firmware model, mocap noise and
/// latency, radio latency and loss (defaults of docs/simulation.md): the numbers of the MPC issue.
class TestFormationFlight : public QObject
{
    Q_OBJECT

private slots:
    void lineIntoDiamond()
    {
        const double collisionRadius = engine::FormationLoop::Settings{}.problem.collisionRadius;
        const Eigen::Vector3d centre(0.75, 0.0, 1.0);
        const FlightFigures f = flyFormation(lineAlongX(4, 0.5), shapeOffsets(formation::ShapeKind::Diamond, 4, 1.0),
            12.0, [&](double) { return hoverAt(centre); });
        report("line -> diamond", f);
        QVERIFY(f.timeToFormation <= 6.0);
        QVERIFY(f.meanDeviationAfter < 0.02);
        QVERIFY(f.minPairDistance >= 0.9 * collisionRadius);
        QCOMPARE(f.rejected, 0u);
    }

    void squareIntoDiamondBreaksTheTie()
    {
        // Every corner of the square is equally far from two vertices of the diamond: two optimal
        // assignments (all turn left or all turn right) that a symmetric MPC could fight over
        // (docs/controller.md, 5. Formation taxonomy). The assignment's tie rule picks one, the same
        // every time, and the drones rotate together without meeting.
        const double collisionRadius = engine::FormationLoop::Settings{}.problem.collisionRadius;
        const double half = 0.5;
        const std::vector<Eigen::Vector3d> square = {{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}};
        const double r = half * std::sqrt(2.0);
        const std::vector<Eigen::Vector3d> diamond = {{r, 0, 0}, {0, r, 0}, {-r, 0, 0}, {0, -r, 0}};
        std::vector<Eigen::Vector3d> start, absolute;
        const Eigen::Vector3d centre(1.0, 1.0, 1.0);
        for (const Eigen::Vector3d &s : square)
            start.push_back(s + Eigen::Vector3d(centre.x(), centre.y(), 0.0));
        for (const Eigen::Vector3d &d : diamond)
            absolute.push_back(d + centre);
        std::vector<Eigen::Vector3d> hovering;
        for (const Eigen::Vector3d &s : start)
            hovering.push_back(s + Eigen::Vector3d(0, 0, 1.0));
        const std::vector<int> first = formation::SlotAssigner::assign(hovering, absolute).value();
        QCOMPARE(formation::SlotAssigner::assign(hovering, absolute).value(), first);
        const FlightFigures f = flyFormation(start, diamond, 12.0, [&](double) { return hoverAt(centre); }, first);
        report("square -> diamond (tie)", f);
        QVERIFY(f.timeToFormation <= 6.0);
        QVERIFY(f.meanDeviationAfter < 0.02);
        QVERIFY(f.minPairDistance >= 0.9 * collisionRadius);
        QCOMPARE(f.rejected, 0u);
    }

    void sixteenDronesIntoGrid()
    {
        const double collisionRadius = engine::FormationLoop::Settings{}.problem.collisionRadius;
        std::vector<Eigen::Vector3d> start;
        for (int i = 0; i < 16; ++i)
            start.emplace_back(0.5 * (i % 8), 0.8 * (i / 8), 0.0);
        const FlightFigures f = flyFormation(start, shapeOffsets(formation::ShapeKind::Grid, 16, 0.8), 12.0,
            [](double) { return hoverAt({1.75, 0.4, 1.2}); });
        report("16 drones -> grid", f);
        QVERIFY(f.timeToFormation <= 8.0);
        QVERIFY(f.meanDeviationAfter < 0.02);
        QVERIFY(f.minPairDistance >= 0.9 * collisionRadius);
        QCOMPARE(f.rejected, 0u);
    }

    void followsAMovingReference()
    {
        const double collisionRadius = engine::FormationLoop::Settings{}.problem.collisionRadius;
        // After 4 s in place, the virtual point circles at 0.25 m/s (radius 1 m).
        const auto mission = [](double t) {
            formation::MissionReference m = hoverAt({0.75, 0.0, 1.0});
            if (t > 4.0) {
                const double w = 0.25, a = w * (t - 4.0);
                m.position = Eigen::Vector3d(0.75 + std::sin(a), 1.0 - std::cos(a), 1.0);
                m.velocity = Eigen::Vector3d(w * std::cos(a), w * std::sin(a), 0.0);
            }
            return m;
        };
        // The thesis §6.9 variant: the speed reference is tracked too.
        engine::FormationLoop::Settings settings;
        settings.problem.speedReference = true;
        const FlightFigures f = flyFormation(lineAlongX(4, 0.5), shapeOffsets(formation::ShapeKind::Diamond, 4, 1.0),
            16.0, mission, {}, {}, settings, 12.0);
        report("moving reference", f);
        QVERIFY(f.timeToFormation <= 6.0);
        QVERIFY(f.meanDeviationAfter < 0.02);
        QVERIFY(f.minPairDistance >= 0.9 * collisionRadius);
    }

    void tenMinutesWithoutARejectedStep()
    {
        // A diamond circling slowly for ten minutes (thesis §6.10 timing runs are that long).
        engine::FormationLoop::Settings settings;
        settings.problem.speedReference = true;
        const auto mission = [](double t) {
            formation::MissionReference m = hoverAt({0.75, 0.0, 1.0});
            const double w = 0.1, a = w * t;
            m.position = Eigen::Vector3d(0.75 + 0.5 * std::sin(a), 0.5 - 0.5 * std::cos(a), 1.0);
            m.velocity = Eigen::Vector3d(0.05 * std::cos(a), 0.05 * std::sin(a), 0.0);
            return m;
        };
        const FlightFigures f = flyFormation(lineAlongX(4, 0.5), shapeOffsets(formation::ShapeKind::Diamond, 4, 1.0),
            600.0, mission, {}, {}, settings, 595.0);
        report("ten minutes", f);
        QCOMPARE(f.rejected, 0u);
        QVERIFY(std::isfinite(f.meanDeviationAfter));
        QVERIFY(f.meanDeviationAfter < 0.02);
        QVERIFY(f.maxDeviationAfter < 0.06);
    }

    void forcedDivergenceIsDetectedAndFallsBack()
    {
        // A residual bound the solver cannot meet: every step is rejected, reported, and the
        // per-drone fallback keeps the swarm at its slots instead of flying on a bad solution.
        engine::FormationLoop::Settings settings;
        settings.solver.maxResidual = 1e-12;
        settings.solver.trustedResidual = 1e-12;
        const FlightFigures f = flyFormation(lineAlongX(4, 0.5), shapeOffsets(formation::ShapeKind::Diamond, 4, 1.0),
            8.0, [](double) { return hoverAt({0.75, 0.0, 1.0}); }, {}, {}, settings);
        report("forced divergence", f);
        QVERIFY(f.rejected >= 790u); // every one of the 800 ticks
        QVERIFY(f.timeToFormation <= 6.0);
        QVERIFY(f.minPairDistance >= 0.9 * settings.problem.collisionRadius);
    }
};

QTEST_GUILESS_MAIN(TestFormationFlight)
#include "tst_formationflight.moc"
