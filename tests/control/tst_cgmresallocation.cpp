// No heap allocation in CgmresSolver::update() (nor in the initialisations and the residual
// query), including the rejection paths. Every malloc-family call of this executable is counted
// while the counter is armed: glibc lets a program interpose malloc, and both operator new and
// Eigen's aligned_malloc end in it, so this sees every heap allocation the solver could make.

#include "control/CgmresSolver.h"
#include "control/CollisionSafetyFilter.h"
#include "control/ConsensusController.h"
#include "control/DecentralizedMpcController.h"
#include "control/FormationProblem.h"
#include "control/PotentialFieldController.h"

#include "TestProblems.h"

#include "../support/AddressSanitizer.h"

#include <QTest>

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdlib>

#if SWARM_ADDRESS_SANITIZER
#define SWARM_COUNT_MALLOC 0 // ASan owns malloc; the counting test is skipped
#else
#define SWARM_COUNT_MALLOC 1
#endif

namespace {
std::atomic<bool> g_armed{false};
int *volatile g_escape = nullptr; // keeps the probe allocation from being elided
std::atomic<long> g_allocations{0};
} // namespace

#if SWARM_COUNT_MALLOC
namespace {
void countAllocation()
{
    if (g_armed.load(std::memory_order_relaxed))
        g_allocations.fetch_add(1, std::memory_order_relaxed);
}
} // namespace

extern "C" {
void *__libc_malloc(std::size_t size);
void *__libc_calloc(std::size_t count, std::size_t size);
void *__libc_realloc(void *pointer, std::size_t size);
void *__libc_memalign(std::size_t alignment, std::size_t size);

void *malloc(std::size_t size) noexcept
{
    countAllocation();
    return __libc_malloc(size);
}
void *calloc(std::size_t count, std::size_t size) noexcept
{
    countAllocation();
    return __libc_calloc(count, size);
}
void *realloc(void *pointer, std::size_t size) noexcept
{
    countAllocation();
    return __libc_realloc(pointer, size);
}
void *aligned_alloc(std::size_t alignment, std::size_t size) noexcept
{
    countAllocation();
    return __libc_memalign(alignment, size);
}
void *memalign(std::size_t alignment, std::size_t size) noexcept
{
    countAllocation();
    return __libc_memalign(alignment, size);
}
int posix_memalign(void **pointer, std::size_t alignment, std::size_t size) noexcept
{
    countAllocation();
    *pointer = __libc_memalign(alignment, size);
    return *pointer != nullptr ? 0 : 12; // ENOMEM
}
}
#endif

using namespace swarm;
using namespace swarm::control;
using namespace swarm::control::test;

namespace {

/// Counts the heap allocations made while it lives.
class AllocationCounter
{
public:
    AllocationCounter()
    {
        g_allocations.store(0);
        g_armed.store(true);
    }
    ~AllocationCounter() { g_armed.store(false); }
    AllocationCounter(const AllocationCounter &) = delete;
    AllocationCounter &operator=(const AllocationCounter &) = delete;
    long count() const { return g_allocations.load(); }
};

CgmresSolver makeSolver(const OptimalControlProblem &problem, const CgmresSettings &settings)
{
    Result<CgmresSolver> created = CgmresSolver::create(problem, settings);
    if (!created)
        qFatal("CgmresSolver::create failed: %s", qPrintable(created.error().toString()));
    return std::move(created).value();
}

} // namespace

Q_DECLARE_METATYPE(swarm::control::WarmStart)

class TestCgmresAllocation : public QObject
{
    Q_OBJECT

private slots:
    void init();
    void counterSeesEigenAndNew();
    void updateDoesNotAllocate_data();
    void updateDoesNotAllocate();
    void rejectionPathsDoNotAllocate();
    void formationProblemDoesNotAllocate_data();
    void formationProblemDoesNotAllocate();
    void decentralizedStepDoesNotAllocate_data();
    void decentralizedStepDoesNotAllocate();
    void classicalControllersDoNotAllocate();
    void safetyFilterDoesNotAllocate();
};

void TestCgmresAllocation::init()
{
    if (!SWARM_COUNT_MALLOC)
        QSKIP("malloc is owned by the sanitizer in this build");
}

void TestCgmresAllocation::counterSeesEigenAndNew()
{
    // Guards against a vacuous pass: the hook must see both kinds of allocation.
    long eigen = 0, plain = 0;
    {
        AllocationCounter counter;
        Eigen::VectorXd v(1000);
        v.setZero();
        eigen = counter.count();
    }
    {
        AllocationCounter counter;
        g_escape = new int[100];
        plain = counter.count();
        delete[] g_escape;
    }
    QVERIFY(eigen >= 1);
    QVERIFY(plain >= 1);
}

void TestCgmresAllocation::updateDoesNotAllocate_data()
{
    QTest::addColumn<QString>("problemName");
    QTest::addColumn<int>("kmax");
    QTest::addColumn<WarmStart>("warmStart");

    QTest::newRow("pendulum") << QStringLiteral("pendulum") << 5 << WarmStart::Previous;
    QTest::newRow("double integrator (Eigen gemv)") << QStringLiteral("doubleIntegrator") << 5 << WarmStart::Previous;
    QTest::newRow("4 drones, shifted by sample") << QStringLiteral("swarm4") << 5 << WarmStart::ShiftedBySample;
    QTest::newRow("4 drones, shifted one block") << QStringLiteral("swarm4") << 5 << WarmStart::ShiftedOneBlock;
    QTest::newRow("16 drones kmax 10") << QStringLiteral("swarm16") << 10 << WarmStart::Zero;
}

void TestCgmresAllocation::updateDoesNotAllocate()
{
    QFETCH(QString, problemName);
    QFETCH(int, kmax);
    QFETCH(WarmStart, warmStart);
    const ProblemCase c = makeProblemCase(problemName);
    CgmresSettings s;
    s.kmax = kmax;
    s.warmStart = warmStart;
    s.newtonKmax = 2 * kmax;
    CgmresSolver solver = makeSolver(*c.problem, s);
    Eigen::VectorXd x = c.x0;
    Eigen::VectorXd dx(c.problem->nx());
    const Eigen::VectorXd zeroRate = Eigen::VectorXd::Zero(c.problem->nx());

    long allocations = 0;
    int trusted = 0;
    {
        AllocationCounter counter;
        trusted += solver.initializeZeroHorizon(0.0, x, c.inputGuess).trusted() ? 1 : 0;
        double t = 0.0;
        for (int k = 0; k < 200; ++k) {
            trusted += solver.update(t, x).trusted() ? 1 : 0;
            c.problem->dynamics(t, x, solver.input(), dx);
            x += s.samplingTime * dx;
            t += s.samplingTime;
        }
        trusted += solver.update(t, x, zeroRate).trusted() ? 1 : 0;
        (void)solver.initializeNewton(t, x);
        (void)solver.optimalityResidual(t, x);
        allocations = counter.count();
    }
    QCOMPARE(allocations, 0L);
    QCOMPARE(trusted, 202);
}

void TestCgmresAllocation::rejectionPathsDoNotAllocate()
{
    PendulumProblem pendulum;
    const PoisonedProblem poisoned(pendulum, Poison::HamiltonianUNaN, 0.5);
    CgmresSolver solver = makeSolver(poisoned, CgmresSettings{});
    const Eigen::Vector2d x0(0.3, -0.2);
    Eigen::Vector2d bad = x0;
    bad(1) = std::numeric_limits<double>::infinity();
    const Eigen::VectorXd guess = Eigen::VectorXd::Zero(1); // an expression would be copied
    int rejected = 0;
    long allocations = 0;
    {
        AllocationCounter counter;
        (void)solver.initializeZeroHorizon(0.0, x0, guess);
        rejected += solver.update(0.0, bad).accepted() ? 0 : 1;
        for (int k = 0; k < 100; ++k)
            rejected += solver.update(0.01 * k, x0).accepted() ? 0 : 1;
        allocations = counter.count();
    }
    QCOMPARE(allocations, 0L);
    QVERIFY(rejected >= 2);
}

void TestCgmresAllocation::formationProblemDoesNotAllocate_data()
{
    QTest::addColumn<bool>("speedReference");
    QTest::newRow("no speed reference") << false;
    QTest::newRow("speed reference") << true;
}

// The per-tick calls of the closed loop on the real formation problem: references, neighbour
// list rebuild (culling on, pairs entering and leaving), solver update.
void TestCgmresAllocation::formationProblemDoesNotAllocate()
{
    QFETCH(bool, speedReference);
    FormationProblemSettings ps;
    ps.speedReference = speedReference;
    ps.maxSpeed = 0.2; // small radius, so the list changes as the drones move
    Result<FormationProblem> created = FormationProblem::create(9, ps);
    QVERIFY(created.ok());
    FormationProblem problem = std::move(created).value();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(problem.nx());
    for (int i = 0; i < 9; ++i)
        FormationProblem::packState(i, Eigen::Vector3d(0.6 * i, -0.5, 0.5), Eigen::Vector3d::Zero(), 0.0, x);
    CgmresSolver solver = makeSolver(problem, CgmresSettings{});
    const Eigen::VectorXd hover = problem.hoverInput();
    Eigen::VectorXd dx(problem.nx());
    long allocations = 0;
    int accepted = 0;
    {
        AllocationCounter counter;
        double t = 0.0;
        for (int i = 0; i < 9; ++i)
            problem.setReference(i, Eigen::Vector3d(i % 3, i / 3, 1.0), Eigen::Vector3d(0.1, 0.0, 0.0), 0.2, t);
        problem.updateNeighbours(x);
        accepted += solver.initializeZeroHorizon(t, x, hover).accepted() ? 1 : 0;
        for (int k = 0; k < 200; ++k) {
            problem.updateNeighbours(x);
            accepted += solver.update(t, x).accepted() ? 1 : 0;
            problem.dynamics(t, x, solver.input(), dx);
            x += CgmresSettings{}.samplingTime * dx;
            t += CgmresSettings{}.samplingTime;
        }
        allocations = counter.count();
    }
    QCOMPARE(allocations, 0L);
    QCOMPARE(accepted, 201);
    QVERIFY(problem.neighbourPairCount() < problem.totalPairCount());
}

void TestCgmresAllocation::decentralizedStepDoesNotAllocate_data()
{
    QTest::addColumn<int>("workers");
    QTest::newRow("pool of 1") << 1;
    QTest::newRow("pool of 2") << 2;
}

void TestCgmresAllocation::decentralizedStepDoesNotAllocate()
{
    // Nine drones on a line 0.25 m apart flying to a grid (collision terms active), with share
    // loss and delay and a neighbour limit, so every path of step() runs: sensing, the nearest-K
    // selection, deliveries, losses, held shares, the solves, the publishing; and the pool's
    // threads (created in create(), before the counter is armed).
    QFETCH(int, workers);
    DecentralizedMpcSettings settings;
    settings.shareLoss = 0.3;
    settings.shareDelay = 2;
    settings.maxNeighbours = 3;
    settings.workers = workers;
    auto created = DecentralizedMpcController::create(9, FormationProblemSettings{}, CgmresSettings{}, settings);
    QVERIFY(created.ok());
    DecentralizedMpcController &controller = *created.value();
    std::vector<ControlledDrone> drones(9);
    std::vector<ControlCommand> commands(9);
    for (int i = 0; i < 9; ++i) {
        drones[static_cast<std::size_t>(i)].position = Eigen::Vector3d(0.25 * i, 0.0, 1.0);
        drones[static_cast<std::size_t>(i)].referencePosition = Eigen::Vector3d(i % 3, i / 3, 1.0);
    }
    long allocations = 0;
    int messages = 0, lost = 0;
    {
        AllocationCounter counter;
        for (int k = 0; k < 100; ++k) {
            const ControllerTick tick = controller.step(0.01 * k, 0.01, drones, commands);
            messages += tick.shareMessages;
            lost += tick.sharesLost;
            for (std::size_t i = 0; i < drones.size(); ++i) {
                const Eigen::Vector3d a = commands[i].force / 0.029 - Eigen::Vector3d(0.0, 0.0, 9.81);
                drones[i].position += 0.01 * drones[i].velocity;
                drones[i].velocity += 0.01 * a;
            }
        }
        controller.reset();
        controller.step(1.0, 0.01, drones, commands);
        allocations = counter.count();
    }
    QCOMPARE(allocations, 0L);
    QVERIFY(messages > 0 && lost > 0);
    QCOMPARE(controller.poolSize(), workers);
}

void TestCgmresAllocation::classicalControllersDoNotAllocate()
{
    // The potential field (neighbour grid rebuilt every step, pairs within the repulsion range)
    // and the consensus in both forms (the discrete one started and reset), 16 drones packed
    // 0.35 m apart on a line flying to a grid.
    const AccelerationCommand vehicle{0.029, 9.81, 0.35};
    std::vector<std::unique_ptr<FormationController>> controllers;
    controllers.push_back(PotentialFieldController::create(16, PotentialFieldSettings{}, vehicle, 0.3).value());
    Eigen::MatrixXd chain = Eigen::MatrixXd::Zero(16, 16);
    for (int i = 1; i < 16; ++i)
        chain(i, i - 1) = 1.0;
    Eigen::VectorXd leader = Eigen::VectorXd::Zero(16);
    leader(0) = 2.0;
    for (const ConsensusForm form : {ConsensusForm::Continuous, ConsensusForm::Discrete}) {
        ConsensusSettings settings;
        settings.form = form;
        controllers.push_back(ConsensusController::create(chain, leader, settings, vehicle).value());
    }
    std::vector<ControlledDrone> drones(16);
    std::vector<ControlCommand> commands(16);
    for (int i = 0; i < 16; ++i) {
        drones[static_cast<std::size_t>(i)].position = Eigen::Vector3d(0.35 * i, 0.0, 1.0);
        drones[static_cast<std::size_t>(i)].referencePosition = Eigen::Vector3d(i % 4, i / 4, 1.0);
    }
    long allocations = 0;
    {
        AllocationCounter counter;
        for (const std::unique_ptr<FormationController> &controller : controllers) {
            for (int k = 0; k < 50; ++k)
                controller->step(0.01 * k, 0.01, drones, commands);
            controller->reset();
            controller->step(0.5, 0.01, drones, commands);
        }
        allocations = counter.count();
    }
    QCOMPARE(allocations, 0L);
}

void TestCgmresAllocation::safetyFilterDoesNotAllocate()
{
    // 16 point masses on two rows 0.4 m apart, each row driven at the other (every drone towards
    // its mirror image), so many barriers act at once, and two obstacles (drones outside the
    // formation, which do not give way): one hovering between the rows, one flying at 0.4 m/s
    // across both; then apply() 200 times, the masses flying the filtered forces.
    const int n = 16;
    const double mass = 0.029, g = 9.81;
    std::array<SafetyObstacle, 2> obstacles{
        SafetyObstacle{Eigen::Vector3d(0.25, 0.2, 1.0), Eigen::Vector3d::Zero()},
        SafetyObstacle{Eigen::Vector3d(1.75, -0.6, 1.0), Eigen::Vector3d(0.0, 0.4, 0.0)}};
    Result<CollisionSafetyFilter> created = CollisionSafetyFilter::create(
        n, static_cast<int>(obstacles.size()), CollisionSafetySettings{}, 0.3, mass, g, 0.35);
    QVERIFY(created);
    CollisionSafetyFilter filter = std::move(created).value();
    std::vector<ControlledDrone> drones(n);
    std::vector<ControlCommand> commands(n);
    for (int i = 0; i < n; ++i)
        drones[static_cast<std::size_t>(i)].position = Eigen::Vector3d(0.5 * (i % 8), i < 8 ? 0.0 : 0.4, 1.0);
    long allocations = 0;
    int constrained = 0;
    double closest = 10.0, closestToObstacle = 10.0;
    {
        AllocationCounter counter;
        for (int k = 0; k < 200; ++k) {
            for (std::size_t i = 0; i < drones.size(); ++i) {
                const double goalY = i < 8 ? 0.4 : 0.0;
                const Eigen::Vector3d toGoal(0.0, goalY - drones[i].position.y(), 0.0);
                commands[i].force = mass * (Eigen::Vector3d(0.0, 0.0, g) + 6.0 * toGoal - 4.0 * drones[i].velocity);
            }
            constrained += filter.apply(drones, commands, obstacles);
            for (std::size_t i = 0; i < drones.size(); ++i) {
                const Eigen::Vector3d a = commands[i].force / mass - Eigen::Vector3d(0.0, 0.0, g);
                drones[i].position += 0.01 * drones[i].velocity;
                drones[i].velocity += 0.01 * a;
            }
            for (SafetyObstacle &o : obstacles)
                o.position += 0.01 * o.velocity;
            for (std::size_t i = 0; i < drones.size(); ++i) {
                for (std::size_t j = i + 1; j < drones.size(); ++j)
                    closest = std::min(closest, (drones[i].position - drones[j].position).norm());
                for (const SafetyObstacle &o : obstacles)
                    closestToObstacle = std::min(closestToObstacle, (drones[i].position - o.position).norm());
            }
        }
        allocations = counter.count();
    }
    QCOMPARE(allocations, 0L);
    QVERIFY2(constrained > 100, qPrintable(QStringLiteral("%1 constrained pairs").arg(constrained)));
    // The point masses fly exactly what the filter commands: the barrier holds up to the Euler step.
    QVERIFY2(closest > 0.99 * filter.barrierDistance(), qPrintable(QStringLiteral("closest %1 m").arg(closest)));
    QVERIFY2(closestToObstacle > 0.99 * filter.barrierDistance(),
             qPrintable(QStringLiteral("closest to an obstacle %1 m").arg(closestToObstacle)));
}

QTEST_GUILESS_MAIN(TestCgmresAllocation)
#include "tst_cgmresallocation.moc"
