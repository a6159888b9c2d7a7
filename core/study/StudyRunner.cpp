#include "study/StudyRunner.h"

#include "log/RunReader.h"
#include "log/StudyStore.h"
#include "session/MissionScript.h"
#include "session/SimulatedSession.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <numeric>
#include <thread>

namespace swarm::study {

QString cellOutcomeName(CellOutcome::Kind kind)
{
    switch (kind) {
    case CellOutcome::Kind::Skipped: return QStringLiteral("skipped");
    case CellOutcome::Kind::Finished: return QStringLiteral("finished");
    case CellOutcome::Kind::Aborted: return QStringLiteral("aborted");
    case CellOutcome::Kind::Failed: return QStringLiteral("failed");
    }
    return {};
}

namespace {

constexpr std::chrono::milliseconds kBusyTimeout{1000};
constexpr std::size_t kQueueCapacity = std::size_t{1} << 19;

CellOutcome flyCell(const mission::Mission &mission, const session::SessionOptions &options)
{
    CellOutcome outcome;
    auto created = session::SimulatedSession::create(mission, options);
    if (!created) {
        outcome.kind = CellOutcome::Kind::Failed;
        outcome.reason = created.error().toString();
        return outcome;
    }
    const double nominalPeriod = created.value()->engine().settings().controlPeriod;
    const session::SessionResult r = created.value()->run();
    created.value().reset(); // the run is finished in the store before it is read back
    outcome.kind = r.finished ? CellOutcome::Kind::Finished : CellOutcome::Kind::Aborted;
    outcome.reason = r.abortReason;
    outcome.runId = r.runId;
    outcome.simulatedSeconds = r.runSeconds;
    outcome.wallSeconds = r.wallSeconds;
    auto reader = log::RunReader::open(options.store->path());
    if (reader) {
        log::MetricsSettings settings;
        settings.nominalPeriod = nominalPeriod;
        if (auto metrics = log::computeRunMetrics(reader.value(), r.runId, settings))
            outcome.metrics = std::move(metrics).value();
    }
    return outcome;
}

} // namespace

StudyRunner::StudyRunner(const StudyPlan &plan, Options options) : m_plan(plan), m_options(std::move(options)) {}

int StudyRunner::threads() const
{
    const int wanted =
        m_options.threads > 0 ? m_options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return std::max(1, std::min(wanted, static_cast<int>(m_plan.runnableCount())));
}

double StudyRunner::cost(const PlannedCell &cell)
{
    if (!cell.mission)
        return 0.0;
    return cell.cell.drones * session::MissionScript(*cell.mission).plannedDuration();
}

Result<StudyRunResult> StudyRunner::run(const CellStarted &started, const CellDone &done)
{
    // First: the study store migrates the file to the schema with the study tables.
    Result<log::StudyStore> tags = log::StudyStore::open(m_options.databasePath);
    if (!tags)
        return tags.error();
    Result<qint64> studyId = tags.value().createStudy(m_options.name, m_options.command);
    if (!studyId)
        return studyId.error();
    const std::vector<PlannedCell> &cells = m_plan.cells();
    std::vector<CellOutcome> outcomes(cells.size());
    // The largest cells first, so the last ones to finish are short and both workers stay busy.
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        if (cells[i].mission)
            order.push_back(i);
        else
            outcomes[i].reason = cells[i].skipped;
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return cost(cells[a]) > cost(cells[b]); });

    const int workers = threads();
    std::vector<std::shared_ptr<log::RunStore>> stores;
    for (int w = 0; w < workers && !order.empty(); ++w) {
        // The workers' stores share the file and take turns at its write lock, one batch at a
        // time (RunStore holds it only while a batch is written): a long busy wait rides out the
        // neighbour's batch, and a deep queue holds a 50-drone cell's records meanwhile.
        log::RunStoreOptions storeOptions;
        storeOptions.busyTimeout = kBusyTimeout;
        storeOptions.queueCapacity = kQueueCapacity;
        auto store = std::make_shared<log::RunStore>(storeOptions);
        if (Status opened = store->open(m_options.databasePath); !opened)
            return opened.error();
        stores.push_back(std::move(store));
    }

    std::atomic<std::size_t> next{0};
    std::mutex report;
    const auto work = [&](const std::shared_ptr<log::RunStore> &store) {
        for (std::size_t k = next++; k < order.size(); k = next++) {
            const std::size_t i = order[k];
            mission::Mission mission = *cells[i].mission;
            // The cells already fill the cores: a decentralized MPC solves its drones on one thread.
            if (workers > 1)
                mission.controller.decentralized.workers = 1;
            session::SessionOptions options;
            options.store = store;
            options.recordPackets = m_options.recordPackets;
            if (started) {
                const std::lock_guard lock(report);
                started(i);
            }
            CellOutcome outcome = flyCell(mission, options);
            const std::lock_guard lock(report); // also serialises the study store's one connection
            if (outcome.runId) {
                if (Status tagged = tags.value().addRun(studyId.value(), outcome.runId, cells[i].cell); !tagged)
                    outcome.reason += (outcome.reason.isEmpty() ? QString() : QStringLiteral("; "))
                        + QStringLiteral("run not tagged with the study: %1").arg(tagged.error().toString());
            }
            outcomes[i] = outcome;
            if (done)
                done(i, outcome);
        }
    };
    std::vector<std::thread> pool;
    for (std::size_t w = 1; w < stores.size(); ++w)
        pool.emplace_back(work, stores[w]);
    if (!stores.empty())
        work(stores.front());
    for (std::thread &t : pool)
        t.join();
    for (const auto &store : stores)
        store->close();
    // Every cell that could fly has flown: the study is complete, whatever each cell's outcome.
    if (Status finished = tags.value().finishStudy(studyId.value(), true); !finished)
        return finished.error();
    return StudyRunResult{studyId.value(), std::move(outcomes)};
}

} // namespace swarm::study
