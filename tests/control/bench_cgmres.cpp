// Rough timing of CgmresSolver::update() on the formation-shaped toy problem, and the measurements
// behind the design choices in CgmresSolver.h (warm start). No assertions: it prints a table.
//   bench_cgmres [updates]

#include "control/UpdateBenchmark.h"

#include "ToySwarmProblem.h"

#include <QCoreApplication>
#include <QTextStream>

using namespace swarm;
using namespace swarm::control;
using namespace swarm::control::test;

namespace {

const char *warmStartName(WarmStart w)
{
    switch (w) {
    case WarmStart::Zero: return "zero";
    case WarmStart::Previous: return "previous";
    case WarmStart::ShiftedOneBlock: return "shifted-one-block";
    case WarmStart::ShiftedBySample: return "shifted-by-sample";
    }
    return "?";
}

void run(QTextStream &out, int drones, int steps, int kmax, WarmStart warmStart, int updates)
{
    ToySwarmProblem problem(drones);
    problem.setLineToGrid();
    CgmresSettings settings;
    settings.horizonSteps = steps;
    settings.kmax = kmax;
    settings.warmStart = warmStart;
    Result<CgmresSolver> created = CgmresSolver::create(problem, settings);
    if (!created) {
        out << created.error().toString() << '\n';
        return;
    }
    CgmresSolver solver = std::move(created).value();
    const Eigen::VectorXd x0 = problem.lineStart();
    (void)solver.initializeZeroHorizon(0.0, x0, problem.hoverInput());
    const UpdateTiming timing = benchmarkClosedLoop(solver, x0, 0.0, updates);
    double slotError = 0.0;
    for (int i = 0; i < drones; ++i)
        slotError = std::max(slotError, (timing.finalState.segment(7 * i, 3)
                                         - problem.reference().segment(7 * i, 3)).norm());
    out << QStringLiteral("%1 %2 %3 %4 %5 | %6 %7 %8 %9 | %10 %11 %12 | %13 %14\n")
               .arg(drones, 3).arg(problem.nx(), 4).arg(steps, 3).arg(kmax, 3)
               .arg(QLatin1String(warmStartName(warmStart)), 18)
               .arg(timing.meanMicroseconds, 8, 'f', 2).arg(timing.medianMicroseconds, 8, 'f', 2)
               .arg(timing.p99Microseconds, 8, 'f', 2).arg(timing.maxMicroseconds, 8, 'f', 2)
               .arg(timing.meanResidual, 9, 'e', 2).arg(timing.finalResidual, 9, 'e', 2)
               .arg(slotError, 7, 'f', 4)
               .arg(timing.rejected).arg(timing.untrusted);
    out.flush();
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const int updates = argc > 1 ? QString::fromLocal8Bit(argv[1]).toInt() : 1000;
    QTextStream out(stdout);
    out << "closed loop from a line to a grid, 100 Hz, Tf = 1 s, alpha = 1, zeta = 100, h = 1e-6; "
        << updates << " updates; times in microseconds (update() only)\n";
    out << "drones nx N kmax warm-start | mean median p99 max | mean||F|| final||F|| slot-err[m] | rejected untrusted\n";
    run(out, 4, 20, 5, WarmStart::Previous, updates); // warm-up
    for (WarmStart w : {WarmStart::Previous, WarmStart::Zero, WarmStart::ShiftedOneBlock,
                        WarmStart::ShiftedBySample})
        run(out, 4, 20, 5, w, updates);
    for (int kmax : {2, 10})
        run(out, 4, 20, kmax, WarmStart::Previous, updates);
    run(out, 4, 10, 5, WarmStart::Previous, updates);
    run(out, 4, 50, 5, WarmStart::Previous, updates);
    run(out, 8, 20, 5, WarmStart::Previous, updates);
    run(out, 16, 20, 5, WarmStart::Previous, updates);
    run(out, 64, 20, 5, WarmStart::Previous, updates / 4 > 0 ? updates / 4 : 1);
    return 0;
}
