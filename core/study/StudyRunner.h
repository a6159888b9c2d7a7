#pragma once

#include "log/FormationMetrics.h"
#include "study/StudyPlan.h"
#include "util/Result.h"

#include <QString>

#include <functional>
#include <optional>
#include <vector>

namespace swarm::study {

/// What became of one cell of a study.
struct CellOutcome
{
    enum class Kind {
        Skipped,  ///< not flown: the plan's reason (a shape that does not admit the count)
        Finished, ///< flown, the run stored finished
        Aborted,  ///< flown, the run stored aborted (reason: its last event)
        Failed,   ///< could not fly: the session refused the mission (reason)
    };
    Kind kind = Kind::Skipped;
    QString reason; ///< why skipped, aborted or failed; or why the run could not be tagged
    qint64 runId = 0;
    double simulatedSeconds = 0.0;
    double wallSeconds = 0.0;
    std::optional<log::RunMetrics> metrics; ///< computed back from the run store (docs/metrics.md)
};

QString cellOutcomeName(CellOutcome::Kind kind); ///< "skipped", "finished", "aborted", "failed"

/// A study as flown: its id in the run store and every cell's outcome, in plan order.
struct StudyRunResult
{
    qint64 studyId = 0;
    std::vector<CellOutcome> outcomes;
};

/**
 * Flies a study's cells in virtual time, in parallel: one session::SimulatedSession per cell on a
 * pool of worker threads (the engine, the simulated world and the session keep no state outside
 * their objects, so sessions on two threads share nothing). Every cell's run goes into the one run
 * store file. Each worker records its cells, one after the other, into its own RunStore, all of
 * them opened before the first cell flies: opening a store marks the runs then 'running' in the
 * file as aborted (RunStore::open), which must not hit a neighbour's live cell.
 */
class StudyRunner
{
public:
    struct Options
    {
        QString databasePath;
        QString name;               ///< the study's name in the store (table studies)
        QString command;            ///< the command line that ran it
        int threads = 0;            ///< 0: std::thread::hardware_concurrency()
        bool recordPackets = false; ///< the radio packets table grows ~30x with them
    };
    /// From a worker thread; calls are serialised (one at a time), in the order things happen.
    using CellStarted = std::function<void(std::size_t cell)>;
    using CellDone = std::function<void(std::size_t cell, const CellOutcome &outcome)>;

    StudyRunner(const StudyPlan &plan, Options options);

    /// The worker threads the run uses.
    int threads() const;
    /// A cell's expected share of the work, for the time left: drones x planned seconds.
    static double cost(const PlannedCell &cell);

    /// Creates the study in the store, flies every runnable cell, tags each cell's run with the
    /// study (log::StudyStore) and finishes the study. Fails only when the run store cannot be
    /// opened or the study not created (nothing flew then).
    Result<StudyRunResult> run(const CellStarted &started, const CellDone &done);

private:
    const StudyPlan &m_plan;
    Options m_options;
};

} // namespace swarm::study
