#include "RunsCommand.h"

#include "CliSupport.h"
#include "RunStoreArguments.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <algorithm>
#include <optional>

namespace swarm::cli {

namespace {

struct RunRow
{
    log::RunSummary run;
    int drones = 0;
    std::optional<double> duration; ///< s, t of the last sample; none without samples
};

Result<std::vector<RunRow>> readRuns(log::RunReader &reader)
{
    auto runs = reader.listRuns();
    if (!runs)
        return runs.error();
    std::vector<RunRow> rows;
    for (const log::RunSummary &run : runs.value()) {
        RunRow row{run, 0, std::nullopt};
        auto drones = reader.drones(run.id);
        if (!drones)
            return drones.error();
        row.drones = static_cast<int>(drones.value().size());
        // Flight time is the last sample's t (virtual time in simulation), not ended_at -
        // started_at, which is wall time.
        auto duration = reader.lastSampleTime(run.id);
        if (!duration)
            return duration.error();
        row.duration = duration.value();
        rows.push_back(std::move(row));
    }
    return rows;
}

QString isoUtc(const QDateTime &time)
{
    return time.isValid() ? time.toUTC().toString(Qt::ISODateWithMs) : QString();
}

QJsonObject toJson(const QString &path, const std::vector<RunRow> &rows)
{
    QJsonArray runs;
    for (const RunRow &r : rows) {
        runs.append(QJsonObject{
            {QStringLiteral("id"), r.run.id},
            {QStringLiteral("started_at"), isoUtc(r.run.info.startedAt)},
            {QStringLiteral("ended_at"), r.run.endedAt.isValid() ? QJsonValue(isoUtc(r.run.endedAt)) : QJsonValue()},
            {QStringLiteral("mission_name"), r.run.info.missionName},
            {QStringLiteral("controller"), r.run.info.controller},
            {QStringLiteral("status"), QLatin1String(log::runStatusName(r.run.status))},
            {QStringLiteral("duration_s"), r.duration ? QJsonValue(*r.duration) : QJsonValue()},
            {QStringLiteral("drone_count"), r.drones},
        });
    }
    return QJsonObject{{QStringLiteral("db"), path}, {QStringLiteral("runs"), runs}};
}

void printTable(const QString &path, const std::vector<RunRow> &rows)
{
    QTextStream out(stdout);
    if (rows.empty()) {
        out << "No runs in " << path << ".\n";
        return;
    }
    int missionWidth = 7;
    for (const RunRow &r : rows)
        missionWidth = std::max(missionWidth, static_cast<int>(r.run.info.missionName.size()));
    missionWidth = std::min(missionWidth, 40);
    out << QStringLiteral("%1  %2  %3  %4  %5  %6\n")
               .arg(QStringLiteral("id"), 4)
               .arg(QStringLiteral("started (UTC)"), -19)
               .arg(QStringLiteral("mission"), -missionWidth)
               .arg(QStringLiteral("status"), -8)
               .arg(QStringLiteral("duration"), 9)
               .arg(QStringLiteral("drones"), 6);
    for (const RunRow &r : rows) {
        const QString started = r.run.info.startedAt.isValid()
                                    ? r.run.info.startedAt.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"))
                                    : QStringLiteral("?");
        const QString duration = r.duration ? QStringLiteral("%1 s").arg(*r.duration, 0, 'f', 2) : QStringLiteral("-");
        out << QStringLiteral("%1  %2  %3  %4  %5  %6\n")
                   .arg(r.run.id, 4)
                   .arg(started, -19)
                   .arg(r.run.info.missionName.left(missionWidth), -missionWidth)
                   .arg(QLatin1String(log::runStatusName(r.run.status)), -8)
                   .arg(duration, 9)
                   .arg(r.drones, 6);
    }
}

} // namespace

int runRuns(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Lists the runs of a run store: id, start time (UTC), mission, status, flight duration "
        "(last sample) and number of drones."));
    const QCommandLineOption help = parser.addHelpOption();
    const QCommandLineOption db = runStoreOption();
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print the runs as one JSON object."));
    parser.addOptions({db, json});
    if (auto exit = parseArguments(parser, help, arguments))
        return *exit;

    auto reader = openRunStore(parser.value(db));
    if (!reader)
        return fail(reader.error().toString());
    auto rows = readRuns(reader.value());
    if (!rows)
        return fail(rows.error().toString());
    if (parser.isSet(json))
        QTextStream(stdout) << QJsonDocument(toJson(reader.value().path(), rows.value())).toJson(QJsonDocument::Compact) << '\n';
    else
        printTable(reader.value().path(), rows.value());
    return 0;
}

} // namespace swarm::cli
