// DerivativeChecker on nonlinear toy problems: correct gradients pass at 1e-6 relative, a
// forgotten lambda^T f_x term is caught.

#include "control/DerivativeChecker.h"

#include "TestProblems.h"

#include <QTest>

#include <random>

using namespace swarm::control;
using namespace swarm::control::test;

namespace {

Eigen::VectorXd randomVector(std::mt19937 &rng, Eigen::Index size, double scale)
{
    std::normal_distribution<double> normal(0.0, scale);
    Eigen::VectorXd v(size);
    for (Eigen::Index i = 0; i < size; ++i)
        v(i) = normal(rng);
    return v;
}

} // namespace

class TestDerivativeChecker : public QObject
{
    Q_OBJECT

private slots:
    void correctGradientsPass_data();
    void correctGradientsPass();
    void missingTermIsCaught();
    void nonFiniteOutputFails();
};

void TestDerivativeChecker::correctGradientsPass_data()
{
    QTest::addColumn<QString>("problemName");
    QTest::addColumn<double>("stateSpread");
    QTest::addColumn<bool>("packed"); // drones 0.1 m apart: every collision pair active

    QTest::newRow("pendulum") << QStringLiteral("pendulum") << 1.5 << false;
    QTest::newRow("unicycle") << QStringLiteral("unicycle") << 1.0 << false;
    QTest::newRow("double integrator") << QStringLiteral("doubleIntegrator") << 1.0 << false;
    // Tilt is active whenever the random horizontal force exceeds tan(20 deg) a_z.
    QTest::newRow("3 drones, collision active") << QStringLiteral("swarm3") << 0.03 << true;
    QTest::newRow("4 drones, spread out") << QStringLiteral("swarm4") << 1.0 << false;
}

void TestDerivativeChecker::correctGradientsPass()
{
    QFETCH(QString, problemName);
    QFETCH(double, stateSpread);
    QFETCH(bool, packed);
    ProblemCase c = makeProblemCase(problemName);
    const Eigen::Index drones = c.problem->nx() / ToySwarmProblem::stateSize;
    if (packed)
        for (Eigen::Index i = 0; i < drones; ++i)
            c.x0.segment(ToySwarmProblem::stateSize * i, 3) = Eigen::Vector3d(0.1 * static_cast<double>(i), 0.0, 1.0);
    const DerivativeChecker checker(*c.problem);
    std::mt19937 rng(42);
    double worst = 0.0;
    for (int point = 0; point < 8; ++point) {
        const double t = 0.37 * point;
        const Eigen::VectorXd x = c.x0 + randomVector(rng, c.problem->nx(), stateSpread);
        if (packed) {
            for (Eigen::Index i = 0; i < drones; ++i)
                for (Eigen::Index j = i + 1; j < drones; ++j)
                    QVERIFY((x.segment(7 * i, 3) - x.segment(7 * j, 3)).norm() < 0.3);
        }
        const Eigen::VectorXd u = c.inputGuess + randomVector(rng, c.problem->nu(), 3.0);
        const Eigen::VectorXd lambda = randomVector(rng, c.problem->nx(), 2.0);
        const DerivativeCheckReport report = checker.check(t, x, u, lambda);
        QVERIFY2(report.passed(1e-6), qPrintable(report.describe()));
        worst = std::max(worst, report.worstRelativeError());
    }
    qInfo("worst relative gradient error over 8 points: %.3g", worst);
}

void TestDerivativeChecker::missingTermIsCaught()
{
    const WrongPendulumProblem wrong;
    const DerivativeChecker checker(wrong);
    const DerivativeCheckReport report =
        checker.check(0.0, Eigen::Vector2d(0.4, 0.1), Eigen::VectorXd::Constant(1, 0.5),
                      Eigen::Vector2d(0.3, 1.2));
    QVERIFY(!report.passed(1e-6));
    QVERIFY2(report.hamiltonianX.relativeError > 1e-1, qPrintable(report.describe()));
    QCOMPARE(report.hamiltonianX.worstIndex, Eigen::Index(0));
    QVERIFY(report.hamiltonianU.relativeError < 1e-6);
    QVERIFY(report.terminalX.relativeError < 1e-6);
}

void TestDerivativeChecker::nonFiniteOutputFails()
{
    PendulumProblem pendulum;
    const PoisonedProblem poisoned(pendulum, Poison::HamiltonianUNaN, 0.0);
    const DerivativeChecker checker(poisoned);
    const DerivativeCheckReport report =
        checker.check(1.0, Eigen::Vector2d(0.4, 0.1), Eigen::VectorXd::Constant(1, 0.5),
                      Eigen::Vector2d(0.3, 1.2));
    QVERIFY(!report.finite);
    QVERIFY(!report.passed(1.0));
}

QTEST_GUILESS_MAIN(TestDerivativeChecker)
#include "tst_derivativechecker.moc"
