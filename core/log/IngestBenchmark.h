#pragma once

#include "util/Result.h"

#include <QString>

namespace swarm::log {

struct IngestFigure
{
    double rowsPerSecond = 0.0; ///< committed sample rows per wall-clock second, open to final flush
    qint64 rows = 0;            ///< rows committed
    quint64 dropped = 0;        ///< must be 0: the producer paces itself on the queue depth
    double seconds = 0.0;
};

/// Hook for `swarmstation-bench log`: writes `rows` samples (4 drones, realistic values) through
/// a RunStore into a fresh file at `path` and measures sustained ingest. The producer backs off
/// while the queue is three-quarters full, so the figure is the writer's throughput, not the
/// queue's. The file is deleted first.
Result<IngestFigure> measureIngest(const QString &path, qint64 rows);

/// Convenience: rowsPerSecond of measureIngest, or a negative value on error.
double ingestRowsPerSecond(const QString &path, qint64 rows);

} // namespace swarm::log
