#pragma once

#include "log/FormationMetrics.h"
#include "util/Result.h"

#include <QString>
#include <QStringList>

namespace swarm::ui {

/// The run's formation metrics at the end of a sortie, from the run store alone (docs/metrics.md:
/// computed from the store, the same for simulated and real flights). The run is
/// still recording: its store is flushed first so the last samples of the landing are in.
namespace sortieReport {

/// Reads the metrics of `runId` from the store at `databasePath` (read-only, beside the writer).
Result<log::RunMetrics> compute(const QString &databasePath, qint64 runId);
/// One line for the operator: who flew, T_f, mean and max deviation, time in formation, minimum
/// distance, safety events, whether all landed.
QString text(const log::RunMetrics &metrics, const QStringList &flown);

} // namespace sortieReport

} // namespace swarm::ui
