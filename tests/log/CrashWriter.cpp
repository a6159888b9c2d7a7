// Helper for tst_runstorecrash: writes a 4-drone, 100 Hz run until it is killed. Prints
// "started <run id>" once the run exists; t = 0 is that moment.

#include "RunStoreTestSupport.h"

#include "log/RunStore.h"

#include <QCoreApplication>

#include <chrono>
#include <cstdio>
#include <thread>

using namespace swarm::log;

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    if (argc < 2) {
        std::fprintf(stderr, "usage: log_crash_writer <file.db>\n");
        return 2;
    }
    RunStore store;
    if (auto opened = store.open(QString::fromLocal8Bit(argv[1])); !opened) {
        std::fprintf(stderr, "%s\n", qPrintable(opened.error().toString()));
        return 1;
    }
    auto run = store.startRun(test::makeRunInfo(QStringLiteral("crash")), test::makeDrones(4));
    if (!run) {
        std::fprintf(stderr, "%s\n", qPrintable(run.error().toString()));
        return 1;
    }
    std::printf("started %lld\n", static_cast<long long>(run.value()));
    std::fflush(stdout);
    const auto start = std::chrono::steady_clock::now();
    // Bounded in case the parent dies without killing us.
    for (long tick = 0; tick < 100 * 30; ++tick) {
        const auto due = start + std::chrono::milliseconds(10 * tick);
        std::this_thread::sleep_until(due);
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        for (int d = 0; d < 4; ++d)
            store.record(test::makeSample(d, t));
        store.record(TimingRecord{tick, t, 0.01, 0.002, 0.01, 1e-4, QStringLiteral("ok")});
    }
    return 0;
}
