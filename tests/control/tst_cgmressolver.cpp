// Unit tests of CgmresSolver: the LQ optimum against a Riccati recursion of the same discrete
// problem, horizon growth and zero-horizon initialisation, breakdown detection, settings.

#include "control/CgmresSolver.h"
#include "control/UpdateBenchmark.h"

#include "TestProblems.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace swarm;
using namespace swarm::control;
using namespace swarm::control::test;

Q_DECLARE_METATYPE(swarm::control::CgmresStatus)
Q_DECLARE_METATYPE(swarm::control::test::Poison)
Q_DECLARE_METATYPE(swarm::control::WarmStart)

namespace {

CgmresSolver makeSolver(const OptimalControlProblem &problem, const CgmresSettings &settings)
{
    Result<CgmresSolver> created = CgmresSolver::create(problem, settings);
    if (!created)
        qFatal("CgmresSolver::create failed: %s", qPrintable(created.error().toString()));
    return std::move(created).value();
}

CgmresSettings fixedHorizonSettings(int steps, int kmax)
{
    CgmresSettings s;
    s.horizonSteps = steps;
    s.finalHorizon = 1.0;
    s.horizonGrowthRate = 0.0;
    s.samplingTime = 0.01;
    s.zeta = 100.0;
    s.kmax = kmax;
    s.finiteDifferenceStep = 1e-6;
    return s;
}

double relativeError(const Eigen::VectorXd &value, const Eigen::VectorXd &reference)
{
    return (value - reference).norm() / reference.norm();
}

LinearQuadraticProblem lqSystem(int which)
{
    return which == 0 ? LinearQuadraticProblem::doubleIntegrator()
                      : LinearQuadraticProblem::randomStable(static_cast<unsigned>(which));
}

} // namespace

class TestCgmresSolver : public QObject
{
    Q_OBJECT

private slots:
    void settingsValidation_data();
    void settingsValidation();
    void horizonSchedule_data();
    void horizonSchedule();
    void zeroHorizonInitialisation_data();
    void zeroHorizonInitialisation();
    void linearQuadraticOptimum_data();
    void linearQuadraticOptimum();
    void linearQuadraticClosedLoop_data();
    void linearQuadraticClosedLoop();
    void nonFiniteProblemOutputIsRejected_data();
    void nonFiniteProblemOutputIsRejected();
    void nonFiniteStateIsRejected_data();
    void nonFiniteStateIsRejected();
    void residualBlowUpIsRejected();
    void gmresBreakdownIsRejected();
    void exactlyOptimalGuessIsNotABreakdown();
    void wrongSizeIsRejected();
    void swarmClosedLoopReachesFormation();
    void benchmarkHookRuns();
};

void TestCgmresSolver::settingsValidation_data()
{
    QTest::addColumn<int>("field");
    QTest::addColumn<double>("value");
    QTest::addColumn<QString>("badField"); // empty: valid

    QTest::newRow("defaults") << 0 << 0.0 << QString();
    QTest::newRow("deadbeat zeta") << 1 << 100.0 << QString();
    QTest::newRow("zeta*dt = 2 diverges") << 1 << 200.0 << QStringLiteral("CgmresSettings.zeta");
    QTest::newRow("zeta 1000 at 100 Hz") << 1 << 1000.0 << QStringLiteral("CgmresSettings.zeta");
    QTest::newRow("kmax 0") << 2 << 0.0 << QStringLiteral("CgmresSettings.kmax");
    QTest::newRow("N 0") << 3 << 0.0 << QStringLiteral("CgmresSettings.horizonSteps");
    QTest::newRow("h 0") << 4 << 0.0 << QStringLiteral("CgmresSettings.finiteDifferenceStep");
    QTest::newRow("trusted above max") << 5 << 1e7 << QStringLiteral("CgmresSettings.trustedResidual");
    QTest::newRow("NaN horizon") << 6 << std::numeric_limits<double>::quiet_NaN()
                                 << QStringLiteral("CgmresSettings.finalHorizon");
}

void TestCgmresSolver::settingsValidation()
{
    QFETCH(int, field);
    QFETCH(double, value);
    QFETCH(QString, badField);
    CgmresSettings s;
    switch (field) {
    case 1: s.zeta = value; break;
    case 2: s.kmax = static_cast<int>(value); break;
    case 3: s.horizonSteps = static_cast<int>(value); break;
    case 4: s.finiteDifferenceStep = value; break;
    case 5: s.trustedResidual = value; break;
    case 6: s.finalHorizon = value; break;
    default: break;
    }
    const Status status = validate(s);
    QCOMPARE(status.ok(), badField.isEmpty());
    PendulumProblem pendulum;
    const Result<CgmresSolver> created = CgmresSolver::create(pendulum, s);
    QCOMPARE(created.ok(), badField.isEmpty());
    if (!badField.isEmpty()) {
        QCOMPARE(status.error().where, badField);
        QCOMPARE(created.error().where, badField);
        QVERIFY(!status.error().what.isEmpty());
    }
}

void TestCgmresSolver::horizonSchedule_data()
{
    QTest::addColumn<double>("finalLength");
    QTest::addColumn<double>("rate");
    QTest::addColumn<double>("start");
    QTest::addColumn<double>("t");
    QTest::addColumn<double>("expected");

    QTest::newRow("at t0 the horizon is zero") << 1.0 << 1.0 << 0.0 << 0.0 << 0.0;
    QTest::newRow("one time constant") << 1.0 << 1.0 << 0.0 << 1.0 << 1.0 - std::exp(-1.0);
    QTest::newRow("ln 2 / alpha: half") << 2.0 << 3.0 << 0.5 << 0.5 + std::log(2.0) / 3.0 << 1.0;
    QTest::newRow("first 100 Hz sample") << 1.0 << 1.0 << 0.0 << 0.01 << 0.009950166250831947;
    QTest::newRow("tiny t, expm1 accuracy") << 1.0 << 1.0 << 0.0 << 1e-12 << 1e-12;
    QTest::newRow("before t0 clamps to zero") << 1.0 << 1.0 << 2.0 << 1.0 << 0.0;
    QTest::newRow("long after: Tf") << 1.5 << 1.0 << 0.0 << 60.0 << 1.5;
    QTest::newRow("alpha 0: fixed") << 1.5 << 0.0 << 0.0 << 0.0 << 1.5;
    QTest::newRow("alpha < 0: fixed") << 0.8 << -1.0 << 3.0 << 3.0 << 0.8;
}

void TestCgmresSolver::horizonSchedule()
{
    QFETCH(double, finalLength);
    QFETCH(double, rate);
    QFETCH(double, start);
    QFETCH(double, t);
    QFETCH(double, expected);
    const HorizonSchedule schedule(finalLength, rate, start);
    QVERIFY2(std::abs(schedule.length(t) - expected) <= 1e-15 + 1e-13 * expected,
             qPrintable(QString::number(schedule.length(t), 'g', 17)));
}

void TestCgmresSolver::zeroHorizonInitialisation_data()
{
    QTest::addColumn<QString>("problemName");
    QTest::addColumn<double>("startTime");

    QTest::newRow("pendulum") << QStringLiteral("pendulum") << 0.0;
    QTest::newRow("unicycle, t0 = 3.5") << QStringLiteral("unicycle") << 3.5;
    QTest::newRow("double integrator") << QStringLiteral("doubleIntegrator") << 0.0;
    QTest::newRow("4-drone swarm") << QStringLiteral("swarm4") << 1.0;
}

void TestCgmresSolver::zeroHorizonInitialisation()
{
    QFETCH(QString, problemName);
    QFETCH(double, startTime);
    const ProblemCase c = makeProblemCase(problemName);
    CgmresSettings s; // growing horizon: Tf = 1 s, alpha = 1
    CgmresSolver solver = makeSolver(*c.problem, s);

    const CgmresReport init = solver.initializeZeroHorizon(startTime, c.x0, c.inputGuess);
    QVERIFY2(init.trusted(), qPrintable(init.describe()));
    QCOMPARE(init.horizon, 0.0);
    QVERIFY(init.optimalityResidual <= s.initTolerance);
    QVERIFY(solver.solution().allFinite());
    QCOMPARE(solver.solutionRate().norm(), 0.0);
    // With T(t0) = 0 the full residual is N copies of the zero-horizon one, so it is small too.
    const double full = solver.optimalityResidual(startTime, c.x0);
    QVERIFY2(full <= std::sqrt(static_cast<double>(s.horizonSteps)) * s.initTolerance,
             qPrintable(QString::number(full)));
    // Every grid point holds the same input.
    for (Eigen::Index i = 1; i < s.horizonSteps; ++i)
        QCOMPARE(solver.solution().segment(i * solver.nu(), solver.nu()), solver.input().eval());

    // The horizon then opens and the first updates, in closed loop with the model as plant
    // (update() predicts x-dot from the model, so a frozen x would contradict it), are trusted.
    double t = startTime;
    Eigen::VectorXd x = c.x0;
    Eigen::VectorXd dx(c.problem->nx());
    for (int k = 0; k < 20; ++k) {
        const CgmresReport report = solver.update(t, x);
        QVERIFY2(report.trusted(), qPrintable(report.describe()));
        QCOMPARE(report.horizon, solver.horizonLength(t));
        c.problem->dynamics(t, x, solver.input(), dx);
        x += s.samplingTime * dx;
        t += s.samplingTime;
    }
    QVERIFY(std::abs(solver.horizonLength(startTime + 0.2) - (1.0 - std::exp(-0.2))) < 1e-15);
}

void TestCgmresSolver::linearQuadraticOptimum_data()
{
    QTest::addColumn<int>("system"); // 0: double integrator, else random stable with that seed
    QTest::addColumn<int>("steps");
    QTest::addColumn<int>("kmax");
    QTest::addColumn<bool>("newton");
    QTest::addColumn<int>("updates");
    QTest::addColumn<WarmStart>("warmStart");
    QTest::addColumn<double>("tolerance");

    QTest::newRow("double integrator, continuation") << 0 << 10 << 5 << false << 400 << WarmStart::Previous << 1e-4;
    QTest::newRow("double integrator, N 20 kmax 10") << 0 << 20 << 10 << false << 400 << WarmStart::Previous << 1e-4;
    QTest::newRow("random seed 7, continuation") << 7 << 10 << 5 << false << 400 << WarmStart::Previous << 1e-4;
    QTest::newRow("random seed 11, continuation") << 11 << 20 << 5 << false << 600 << WarmStart::Previous << 1e-4;
    QTest::newRow("random seed 7, zero warm start") << 7 << 10 << 5 << false << 400 << WarmStart::Zero << 1e-4;
    QTest::newRow("random seed 7, shifted one block") << 7 << 10 << 5 << false << 400 << WarmStart::ShiftedOneBlock << 1e-4;
    QTest::newRow("random seed 7, shifted by sample") << 7 << 10 << 5 << false << 400 << WarmStart::ShiftedBySample << 1e-4;
    QTest::newRow("double integrator, full Newton") << 0 << 20 << 0 << true << 0 << WarmStart::Previous << 1e-6;
    QTest::newRow("random seed 11, full Newton") << 11 << 20 << 0 << true << 0 << WarmStart::Previous << 1e-6;
}

void TestCgmresSolver::linearQuadraticOptimum()
{
    QFETCH(int, system);
    QFETCH(int, steps);
    QFETCH(int, kmax);
    QFETCH(bool, newton);
    QFETCH(int, updates);
    QFETCH(WarmStart, warmStart);
    QFETCH(double, tolerance);

    const LinearQuadraticProblem problem = lqSystem(system);
    CgmresSettings s = fixedHorizonSettings(steps, newton ? 5 : kmax);
    s.warmStart = warmStart;
    if (newton) {
        s.newtonKmax = static_cast<int>(problem.nu()) * steps; // full Krylov space: exact
        s.initMaxIterations = 3;
        s.initTolerance = 1e-10;
    }
    CgmresSolver solver = makeSolver(problem, s);
    const Eigen::VectorXd x0 = (Eigen::VectorXd(4) << 1.0, -0.5, -0.8, 0.3).finished();
    const Eigen::VectorXd optimum = problem.riccatiSequence(x0, s.finalHorizon, steps);

    const CgmresReport init = solver.initializeZeroHorizon(0.0, x0, Eigen::VectorXd::Zero(problem.nu()));
    QVERIFY2(init.trusted(), qPrintable(init.describe()));
    // With a fixed horizon the zero-horizon solution is only a guess.
    QVERIFY(relativeError(solver.input(), optimum.head(problem.nu())) > 1e-2);

    if (newton) {
        const CgmresReport report = solver.initializeNewton(0.0, x0);
        QVERIFY2(report.trusted(), qPrintable(report.describe()));
        QVERIFY(report.newtonIterations >= 1);
    } else {
        // Frozen state: x-dot = 0, and F_t = 0 for this time-invariant, fixed-horizon problem,
        // so the continuation's fixed point is F = 0 (zeta dt = 1: inexact Newton steps).
        const Eigen::VectorXd zeroRate = Eigen::VectorXd::Zero(problem.nx());
        for (int k = 0; k < updates; ++k) {
            const CgmresReport report = solver.update(0.0, x0, zeroRate);
            QVERIFY2(report.accepted(), qPrintable(report.describe()));
        }
    }
    const double inputError = relativeError(solver.input(), optimum.head(problem.nu()));
    const double sequenceError = relativeError(solver.solution(), optimum);
    qInfo("first input relative error %.3g, whole sequence %.3g, ||F|| %.3g", inputError,
          sequenceError, solver.optimalityResidual(0.0, x0));
    QVERIFY2(inputError < tolerance, qPrintable(QString::number(inputError)));
    QVERIFY2(sequenceError < tolerance, qPrintable(QString::number(sequenceError)));
}

void TestCgmresSolver::linearQuadraticClosedLoop_data()
{
    QTest::addColumn<int>("system");
    QTest::addColumn<int>("kmax");
    QTest::addColumn<double>("tolerance");

    QTest::newRow("double integrator kmax 5") << 0 << 5 << 1e-4;
    QTest::newRow("random seed 7 kmax 5") << 7 << 5 << 1e-4;
    QTest::newRow("random seed 11 kmax 10") << 11 << 10 << 1e-4;
}

void TestCgmresSolver::linearQuadraticClosedLoop()
{
    // The plant is the model integrated by the same explicit Euler at dt_s. An update at (t, x)
    // integrates U to t + dt_s: it aims at F(U_new, x + dt_s f(x, u0_old), t + dt_s) = 0, so
    // input() afterwards is the optimum for that predicted next state, not for x. For a linear
    // problem this is exact up to the GMRES residual: F_new = dt_s r_GMRES when zeta dt_s = 1.
    QFETCH(int, system);
    QFETCH(int, kmax);
    QFETCH(double, tolerance);
    const LinearQuadraticProblem problem = lqSystem(system);
    const int steps = 10;
    CgmresSettings s = fixedHorizonSettings(steps, kmax);
    CgmresSolver solver = makeSolver(problem, s);
    Eigen::VectorXd x = (Eigen::VectorXd(4) << 1.0, -0.5, -0.8, 0.3).finished();
    QVERIFY(solver.initializeZeroHorizon(0.0, x, Eigen::VectorXd::Zero(problem.nu())).accepted());
    QVERIFY(solver.initializeNewton(0.0, x).accepted()); // newtonKmax = kmax: approximate start

    double t = 0.0;
    Eigen::VectorXd dx(problem.nx());
    double worstNext = 0.0;
    double worstCurrent = 0.0;
    for (int k = 0; k < 300; ++k) {
        problem.dynamics(t, x, solver.input(), dx);
        const Eigen::VectorXd predicted = x + s.samplingTime * dx;
        const CgmresReport report = solver.update(t, x);
        QVERIFY2(report.accepted(), qPrintable(report.describe()));
        if (k >= 100) {
            const Eigen::VectorXd next = problem.riccatiSequence(predicted, s.finalHorizon, steps);
            const Eigen::VectorXd now = problem.riccatiSequence(x, s.finalHorizon, steps);
            worstNext = std::max(worstNext, relativeError(solver.input(), next.head(problem.nu())));
            worstCurrent = std::max(worstCurrent, relativeError(solver.input(), now.head(problem.nu())));
        }
        problem.dynamics(t, x, solver.input(), dx);
        x += s.samplingTime * dx;
        t += s.samplingTime;
    }
    qInfo("worst relative input error over updates 100..299: %.3g against the optimum at the "
          "predicted next state, %.3g against the current state", worstNext, worstCurrent);
    QVERIFY2(worstNext < tolerance, qPrintable(QString::number(worstNext)));
    QVERIFY(worstCurrent > 10 * worstNext); // one sample of lead is visible
}

void TestCgmresSolver::nonFiniteProblemOutputIsRejected_data()
{
    QTest::addColumn<Poison>("poison");
    QTest::addColumn<QString>("function");

    QTest::newRow("NaN from dH/du") << Poison::HamiltonianUNaN << QStringLiteral("hamiltonianGradients");
    QTest::newRow("Inf from dH/dx") << Poison::HamiltonianXInf << QStringLiteral("hamiltonianGradients");
    QTest::newRow("NaN from f") << Poison::DynamicsNaN << QStringLiteral("dynamics");
    QTest::newRow("NaN from phi_x") << Poison::TerminalNaN << QStringLiteral("terminalGradient");
}

void TestCgmresSolver::nonFiniteProblemOutputIsRejected()
{
    QFETCH(Poison, poison);
    QFETCH(QString, function);
    PendulumProblem pendulum;
    const double poisonTime = 1.5; // reached first by the horizon's end, t + T
    PoisonedProblem problem(pendulum, poison, poisonTime);
    CgmresSolver solver = makeSolver(problem, CgmresSettings{});
    const Eigen::Vector2d x0(0.3, -0.2);
    QVERIFY(solver.initializeZeroHorizon(0.0, x0, Eigen::VectorXd::Zero(1)).trusted());

    const double N = solver.settings().horizonSteps;
    double t = 0.0;
    bool rejected = false;
    for (int k = 0; k < 200 && !rejected; ++k, t += 0.01) {
        const Eigen::VectorXd before = solver.solution();
        const Eigen::VectorXd rateBefore = solver.solutionRate();
        const CgmresReport report = solver.update(t, x0);
        // f and H are evaluated at t_i = t (+ h) + i T / N for i < N, phi_x at t (+ h) + T.
        const double h = solver.settings().finiteDifferenceStep;
        const double lastPoint = t + h + solver.horizonLength(t + h);
        const double lastStage = t + h + solver.horizonLength(t + h) * (N - 1) / N;
        const double reached = poison == Poison::TerminalNaN ? lastPoint : lastStage;
        if (report.accepted()) {
            QVERIFY2(reached < poisonTime, qPrintable(report.describe()));
            continue;
        }
        rejected = true;
        QVERIFY2(reached >= poisonTime, qPrintable(report.describe()));
        QCOMPARE(report.status, CgmresStatus::RejectedNonFiniteProblemOutput);
        QCOMPARE(QLatin1String(report.faultFunction), function);
        QVERIFY(report.faultStage >= 0 && report.faultStage <= solver.settings().horizonSteps);
        QVERIFY(!QByteArray(report.reason).isEmpty());
        QVERIFY(!report.describe().isEmpty());
        // The step is rejected: the previous solution is kept, bit for bit, and it is finite.
        QCOMPARE(solver.solution(), before);
        QCOMPARE(solver.solutionRate(), rateBefore);
        QVERIFY(solver.solution().allFinite());
        QVERIFY(solver.input().allFinite());
    }
    QVERIFY(rejected);
}

void TestCgmresSolver::nonFiniteStateIsRejected_data()
{
    QTest::addColumn<double>("value");
    QTest::addColumn<bool>("inTime");
    QTest::addColumn<bool>("inRate");

    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    QTest::newRow("Inf in x") << inf << false << false;
    QTest::newRow("-Inf in x") << -inf << false << false;
    QTest::newRow("NaN in x") << nan << false << false;
    QTest::newRow("NaN time") << nan << true << false;
    QTest::newRow("Inf in x-dot") << inf << false << true;
}

void TestCgmresSolver::nonFiniteStateIsRejected()
{
    QFETCH(double, value);
    QFETCH(bool, inTime);
    QFETCH(bool, inRate);
    const ProblemCase c = makeProblemCase(QStringLiteral("swarm4"));
    CgmresSolver solver = makeSolver(*c.problem, CgmresSettings{});
    QVERIFY(solver.initializeZeroHorizon(0.0, c.x0, c.inputGuess).trusted());
    for (int k = 0; k < 5; ++k)
        QVERIFY(solver.update(0.01 * k, c.x0).trusted());

    const Eigen::VectorXd before = solver.solution();
    Eigen::VectorXd x = c.x0;
    Eigen::VectorXd rate = Eigen::VectorXd::Zero(c.x0.size());
    double t = 0.05;
    if (inTime)
        t = value;
    else if (inRate)
        rate(3) = value;
    else
        x(9) = value;
    const CgmresReport report = inRate ? solver.update(t, x, rate) : solver.update(t, x);
    QCOMPARE(report.status, CgmresStatus::RejectedNonFiniteState);
    QVERIFY(!report.accepted());
    QCOMPARE(solver.solution(), before);
    QVERIFY(solver.input().allFinite());

    // The next good measurement is accepted again.
    const CgmresReport next = solver.update(0.05, c.x0);
    QVERIFY2(next.trusted(), qPrintable(next.describe()));
}

void TestCgmresSolver::residualBlowUpIsRejected()
{
    const LinearQuadraticProblem problem = LinearQuadraticProblem::doubleIntegrator();
    CgmresSettings s = fixedHorizonSettings(10, 5);
    s.maxResidual = 1e3;
    s.trustedResidual = 1.0;
    CgmresSolver solver = makeSolver(problem, s);
    const Eigen::VectorXd x0 = (Eigen::VectorXd(4) << 1.0, -0.5, -0.8, 0.3).finished();
    const Eigen::VectorXd far = Eigen::VectorXd::Constant(problem.nu() * 10, 1e4);
    solver.setSolution(far);
    const CgmresReport report = solver.update(0.0, x0);
    QCOMPARE(report.status, CgmresStatus::RejectedResidualBound);
    QVERIFY(report.optimalityResidual > 1e3 && std::isfinite(report.optimalityResidual));
    QCOMPARE(solver.solution(), far);

    // Between the trusted and the rejection bound the step is taken but flagged.
    solver.setSolution(Eigen::VectorXd::Constant(problem.nu() * 10, 10.0));
    const CgmresReport flagged = solver.update(0.0, x0);
    QCOMPARE(flagged.status, CgmresStatus::Untrusted);
    QVERIFY(flagged.accepted() && !flagged.trusted());
}

void TestCgmresSolver::gmresBreakdownIsRejected()
{
    InputIndependentProblem problem;
    CgmresSolver solver = makeSolver(problem, fixedHorizonSettings(5, 3));
    const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(1, 0.5);
    const CgmresReport init = solver.initializeZeroHorizon(0.0, x0, Eigen::VectorXd::Zero(1));
    QCOMPARE(init.status, CgmresStatus::RejectedGmresBreakdown);
    const CgmresReport report = solver.update(0.0, x0);
    QCOMPARE(report.status, CgmresStatus::RejectedGmresBreakdown);
    QCOMPARE(report.gmresOutcome, GmresOutcome::Breakdown);
    QVERIFY(report.gmresInitialResidual > 0.0);
    QVERIFY(solver.solution().allFinite());
    QCOMPARE(solver.solution().norm(), 0.0);
}

void TestCgmresSolver::exactlyOptimalGuessIsNotABreakdown()
{
    // At x = 0, U = 0 is exactly optimal: F = 0 and b = 0, the 0/0 that autogenu-jupyter's
    // matrixfree_gmres.hpp would divide.
    const LinearQuadraticProblem problem = LinearQuadraticProblem::doubleIntegrator();
    CgmresSolver solver = makeSolver(problem, fixedHorizonSettings(10, 5));
    const Eigen::VectorXd origin = Eigen::VectorXd::Zero(4);
    const CgmresReport init = solver.initializeZeroHorizon(0.0, origin, Eigen::VectorXd::Zero(2));
    QVERIFY(init.trusted());
    QCOMPARE(init.newtonIterations, 0);
    for (int k = 0; k < 3; ++k) {
        const CgmresReport report = solver.update(0.01 * k, origin);
        QVERIFY2(report.trusted(), qPrintable(report.describe()));
        QCOMPARE(report.gmresOutcome, GmresOutcome::ZeroResidual);
        QCOMPARE(report.optimalityResidual, 0.0);
        QCOMPARE(report.gmresIterations, 0);
    }
    QCOMPARE(solver.solution().norm(), 0.0);
}

void TestCgmresSolver::wrongSizeIsRejected()
{
    PendulumProblem problem;
    CgmresSolver solver = makeSolver(problem, CgmresSettings{});
    const Eigen::VectorXd wrong = Eigen::VectorXd::Zero(3);
    QCOMPARE(solver.update(0.0, wrong).status, CgmresStatus::RejectedInvalidArgument);
    QCOMPARE(solver.initializeZeroHorizon(0.0, wrong, Eigen::VectorXd::Zero(1)).status,
             CgmresStatus::RejectedInvalidArgument);
    QCOMPARE(solver.initializeNewton(0.0, wrong).status, CgmresStatus::RejectedInvalidArgument);
    QVERIFY(std::isinf(solver.optimalityResidual(0.0, wrong)));
}

void TestCgmresSolver::swarmClosedLoopReachesFormation()
{
    // Four drones from a line at z = 0.5 to a 2 x 2 grid at z = 1, plant = model (Euler, 100 Hz).
    ToySwarmProblem problem(4);
    problem.setLineToGrid();
    CgmresSolver solver = makeSolver(problem, CgmresSettings{});
    Eigen::VectorXd x = problem.lineStart();
    QVERIFY(solver.initializeZeroHorizon(0.0, x, problem.hoverInput()).trusted());
    Eigen::VectorXd dx(problem.nx());
    double t = 0.0;
    int untrusted = 0;
    double lastResidual = 0.0;
    for (int k = 0; k < 800; ++k) {
        const CgmresReport report = solver.update(t, x);
        QVERIFY2(report.accepted(), qPrintable(report.describe()));
        untrusted += report.trusted() ? 0 : 1;
        lastResidual = report.optimalityResidual;
        problem.dynamics(t, x, solver.input(), dx);
        x += solver.settings().samplingTime * dx;
        t += solver.settings().samplingTime;
    }
    double worstSlotError = 0.0;
    for (int i = 0; i < 4; ++i)
        worstSlotError = std::max(worstSlotError,
                                  (x.segment(7 * i, 3) - problem.reference().segment(7 * i, 3)).norm());
    qInfo("after 8 s: worst slot error %.4f m, ||F|| %.3g, %d untrusted updates", worstSlotError,
          lastResidual, untrusted);
    QCOMPARE(untrusted, 0);
    QVERIFY(lastResidual < 1e-3);
    QVERIFY(worstSlotError < 0.05);
}

void TestCgmresSolver::benchmarkHookRuns()
{
    // The hook the benchmarks call: only its bookkeeping is checked, never the times.
    ToySwarmProblem problem(4);
    problem.setLineToGrid();
    CgmresSolver solver = makeSolver(problem, CgmresSettings{});
    const Eigen::VectorXd x0 = problem.lineStart();
    QVERIFY(solver.initializeZeroHorizon(0.0, x0, problem.hoverInput()).trusted());
    int plantCalls = 0;
    const UpdateTiming timing = benchmarkClosedLoop(
        solver, x0, 0.0, 50, [&](double, const ConstVectorRef &u, Eigen::VectorXd &x) {
            ++plantCalls;
            Eigen::VectorXd dx(problem.nx());
            problem.dynamics(0.0, x, u, dx);
            x += 0.01 * dx;
        });
    QCOMPARE(timing.updates, 50);
    QCOMPARE(plantCalls, 50);
    QCOMPARE(timing.rejected, 0);
    QCOMPARE(timing.untrusted, 0);
    QVERIFY(timing.medianMicroseconds > 0.0);
    QVERIFY(timing.medianMicroseconds <= timing.p99Microseconds);
    QVERIFY(timing.p99Microseconds <= timing.maxMicroseconds);
    QVERIFY(timing.finalState.allFinite());
    QVERIFY(timing.maxResidual >= timing.meanResidual);
}

QTEST_GUILESS_MAIN(TestCgmresSolver)
#include "tst_cgmressolver.moc"
