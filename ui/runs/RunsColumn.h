#pragma once

namespace swarm::ui {

/// The columns of the runs table (RunsBrowser's "runsTable" model), in their order: the browser
/// fills them, the tests find the cells by them.
struct RunsColumn
{
    enum : int {
        RunId,
        Started,
        Mission,
        Status,
        Duration,
        Drones,
        TimeToFormation,
        MeanDeviation,
        MinDistance,
        // The cell of a study's run (docs/study.md), shown while a study is listed.
        Controller,
        Seed,
        Faults,
        Count
    };
    /// The columns of every run; the metrics end here.
    static constexpr int kRunColumns = Controller;
};

} // namespace swarm::ui
