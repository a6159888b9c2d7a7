#pragma once

// The end of a flight on the command line, the same for `simulate` and `fly`: the run's formation
// metrics computed back from the run store (docs/metrics.md, as for any stored run), printed as a
// summary or one JSON object, and the exit code of the flight.

#include "mission/Mission.h"
#include "session/SessionResult.h"

#include <QJsonObject>
#include <QStringList>
#include <QTextStream>

namespace swarm::cli {

/// The name a command-line message gives drone `index`: its mission name, else "drone N".
QString droneName(const mission::Mission &mission, std::size_t index);

struct FlightOutput
{
    QString databasePath;   ///< the run store the flight was recorded in (closed by now)
    double nominalPeriod = 0.01; ///< s, the control period the timing metrics are judged against
    bool json = false;
    QStringList headline;   ///< the summary's first lines (what flew, on which clock)
    QJsonObject extra;      ///< more members of the JSON object (fly: the pre-flight checklist)
    /// The one-line reason on `err` when the run did not finish; empty: the run's abort reason.
    QString reason;
};

/// Reads the run's metrics, prints the summary (or the JSON object {"session", "metrics", "db",
/// ...extra}) on `out`, and returns the exit code: 0 finished, 1 flew but did not finish, 2
/// nothing flew or the metrics could not be read (the one-line reason on `err`).
int reportFlight(const mission::Mission &mission, const session::SessionResult &result, const FlightOutput &output,
                 QTextStream &out, QTextStream &err);

} // namespace swarm::cli
