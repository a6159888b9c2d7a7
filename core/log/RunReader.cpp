#include "log/RunReader.h"

#include "log/Schema.h"

#include <QFileInfo>

#include <sqlite3.h>

#include <limits>

namespace swarm::log {

namespace {

/// The reader's NULL policy for REAL columns (RunReader.h): absent is NaN.
double realOrNaN(const SqliteStatement &st, int column)
{
    return st.columnIsNull(column) ? std::numeric_limits<double>::quiet_NaN() : st.columnDouble(column);
}

constexpr const char *runColumns =
    "SELECT id, started_at, mission_name, mission_json, controller, parameters_json, software_version, "
    "status, ended_at FROM runs ";
}

Result<RunReader> RunReader::open(const QString &path)
{
    // Read-only open would otherwise create nothing but fail obscurely on a missing file.
    if (!path.startsWith(QStringLiteral("file:")) && !QFileInfo::exists(path))
        return makeError(path, QStringLiteral("no such run store file"));
    auto db = SqliteConnection::open(path, SqliteConnection::Mode::ReadOnly);
    if (!db)
        return db.error();
    RunReader reader(std::move(db).value());
    sqlite3_busy_timeout(reader.m_db.get(), 1000);
    auto version = log::schemaVersion(reader.m_db);
    if (!version) {
        // A -wal left in a folder the reader cannot write: SQLite would have to write to use it
        // (docs/run-store.md, Reading a store read-only).
        if (reader.m_db.inReadOnlyFolder()) {
            return makeError(path, version.error().what +
                                       QStringLiteral("; the store has a -wal file its read-only folder keeps from being "
                                                      "read: open it once where its folder is writable"));
        }
        return version.error();
    }
    if (version.value() < 1)
        return makeError(path, QStringLiteral("not a run store (no schema_version table)"));
    if (version.value() > currentSchemaVersion()) {
        return makeError(path, QStringLiteral("schema version %1 is newer than this build knows (%2)")
                                   .arg(version.value())
                                   .arg(currentSchemaVersion()));
    }
    // An older file is read as it is: a reader never migrates (the writer does, on its next
    // open). What the older schema lacks reads as empty (telemetry before version 2).
    reader.m_version = version.value();
    return reader;
}

Result<int> RunReader::schemaVersion() { return log::schemaVersion(m_db); }

Result<QString> RunReader::integrityCheck()
{
    auto check = m_db.prepare("PRAGMA integrity_check", QStringLiteral("checking integrity"));
    if (!check)
        return check.error();
    if (check.value().step() != SQLITE_ROW)
        return m_db.lastError(QStringLiteral("checking integrity"));
    return check.value().columnText(0);
}

Result<std::vector<RunSummary>> RunReader::queryRuns(const char *sql, qint64 runId, const QString &what)
{
    auto query = m_db.prepare(sql, what);
    if (!query)
        return query.error();
    SqliteStatement &st = query.value();
    if (runId > 0)
        st.bind(1, static_cast<std::int64_t>(runId));
    std::vector<RunSummary> runs;
    int rc = SQLITE_ROW;
    while ((rc = st.step()) == SQLITE_ROW) {
        RunSummary run;
        run.id = st.columnInt(0);
        run.info.startedAt = QDateTime::fromString(st.columnText(1), Qt::ISODateWithMs);
        run.info.missionName = st.columnText(2);
        run.info.missionJson = st.columnText(3);
        run.info.controller = st.columnText(4);
        run.info.parametersJson = st.columnText(5);
        run.info.softwareVersion = st.columnText(6);
        const QString status = st.columnText(7);
        const auto parsed = runStatusFromName(status);
        if (!parsed)
            return makeError(m_db.path(), what + QStringLiteral(": run %1 has unknown status '%2'").arg(run.id).arg(status));
        run.status = *parsed;
        if (!st.columnIsNull(8))
            run.endedAt = QDateTime::fromString(st.columnText(8), Qt::ISODateWithMs);
        runs.push_back(std::move(run));
    }
    if (rc != SQLITE_DONE)
        return m_db.lastError(what);
    return runs;
}

Result<std::vector<RunSummary>> RunReader::listRuns()
{
    static const QByteArray sql = QByteArray(runColumns) + "ORDER BY id";
    return queryRuns(sql.constData(), 0, QStringLiteral("listing runs"));
}

Result<RunSummary> RunReader::run(qint64 runId)
{
    static const QByteArray sql = QByteArray(runColumns) + "WHERE id = ?1";
    const QString what = QStringLiteral("reading run %1").arg(runId);
    auto runs = queryRuns(sql.constData(), runId, what);
    if (!runs)
        return runs.error();
    if (runs.value().empty())
        return makeError(m_db.path(), what + QStringLiteral(": no such run"));
    return runs.value().front();
}

Result<std::vector<DroneInfo>> RunReader::drones(qint64 runId)
{
    const QString what = QStringLiteral("reading the drones of run %1").arg(runId);
    auto query = m_db.prepare("SELECT drone, name, uri, rigid_body_id FROM drones WHERE run_id = ?1 ORDER BY drone", what);
    if (!query)
        return query.error();
    SqliteStatement &st = query.value();
    st.bind(1, static_cast<std::int64_t>(runId));
    std::vector<DroneInfo> out;
    int rc = SQLITE_ROW;
    while ((rc = st.step()) == SQLITE_ROW) {
        DroneInfo d;
        d.index = static_cast<int>(st.columnInt(0));
        d.name = st.columnText(1);
        d.uri = st.columnText(2);
        d.rigidBodyId = st.columnIsNull(3) ? -1 : static_cast<int>(st.columnInt(3));
        out.push_back(std::move(d));
    }
    if (rc != SQLITE_DONE)
        return m_db.lastError(what);
    return out;
}

Result<std::vector<SampleRecord>> RunReader::samples(qint64 runId, std::optional<int> drone)
{
    std::vector<SampleRecord> out;
    if (Status read = forEachSample(
            runId, [&out](const SampleRecord &s) { out.push_back(s); }, drone);
        !read)
        return read.error();
    return out;
}

Status RunReader::forEachSample(qint64 runId, const std::function<void(const SampleRecord &)> &visit,
                                std::optional<int> drone)
{
    const QString what = QStringLiteral("reading the samples of run %1").arg(runId);
    auto query = m_db.prepare(
        "SELECT drone, t, x, y, z, vx, vy, vz, yaw, ref_x, ref_y, ref_z, ref_vx, ref_vy, ref_vz, cmd_roll_deg, "
        "cmd_pitch_deg, cmd_yaw_rate_dps, cmd_thrust, flight_state FROM samples "
        "WHERE run_id = ?1 AND (?2 IS NULL OR drone = ?2) ORDER BY t, drone",
        what);
    if (!query)
        return query.error();
    SqliteStatement &st = query.value();
    st.bind(1, static_cast<std::int64_t>(runId));
    if (drone)
        st.bind(2, *drone);
    else
        st.bindNull(2);
    SampleRecord s;
    int rc = SQLITE_ROW;
    while ((rc = st.step()) == SQLITE_ROW) {
        s.drone = static_cast<int>(st.columnInt(0));
        s.t = st.columnDouble(1);
        for (int i = 0; i < 3; ++i) {
            const auto k = static_cast<std::size_t>(i);
            s.position[k] = realOrNaN(st, 2 + i);
            s.velocity[k] = realOrNaN(st, 5 + i);
            s.referencePosition[k] = realOrNaN(st, 9 + i);
            s.referenceVelocity[k] = realOrNaN(st, 12 + i);
        }
        s.yaw = realOrNaN(st, 8);
        s.rollDeg = realOrNaN(st, 15);
        s.pitchDeg = realOrNaN(st, 16);
        s.yawRateDegPerS = realOrNaN(st, 17);
        s.thrust = static_cast<std::uint16_t>(st.columnInt(18)); // NULL reads as 0: no thrust sent
        const std::optional<FlightState> state =
            st.columnIsNull(19) ? std::nullopt : flightStateFromCode(st.columnInt(19));
        s.flightStateKnown = state.has_value();
        s.flightState = state.value_or(FlightState::Idle);
        visit(s);
    }
    if (rc != SQLITE_DONE)
        return m_db.lastError(what);
    return Done{};
}

Result<std::optional<double>> RunReader::lastSampleTime(qint64 runId)
{
    const QString what = QStringLiteral("reading the duration of run %1").arg(runId);
    auto query = m_db.prepare("SELECT MAX(t) FROM samples WHERE run_id = ?1", what);
    if (!query)
        return query.error();
    query.value().bind(1, static_cast<std::int64_t>(runId));
    if (query.value().step() != SQLITE_ROW)
        return m_db.lastError(what);
    if (query.value().columnIsNull(0))
        return std::optional<double>();
    return std::optional<double>(query.value().columnDouble(0));
}

Result<qint64> RunReader::sampleCount(qint64 runId)
{
    const QString what = QStringLiteral("counting the samples of run %1").arg(runId);
    auto query = m_db.prepare("SELECT COUNT(*) FROM samples WHERE run_id = ?1", what);
    if (!query)
        return query.error();
    query.value().bind(1, static_cast<std::int64_t>(runId));
    if (query.value().step() != SQLITE_ROW)
        return m_db.lastError(what);
    return static_cast<qint64>(query.value().columnInt(0));
}

Result<std::vector<TimingRecord>> RunReader::timing(qint64 runId)
{
    std::vector<TimingRecord> out;
    if (Status read = forEachTiming(runId, [&out](const TimingRecord &r) { out.push_back(r); }); !read)
        return read.error();
    return out;
}

Status RunReader::forEachTiming(qint64 runId, const std::function<void(const TimingRecord &)> &visit)
{
    const QString what = QStringLiteral("reading the timing of run %1").arg(runId);
    // The share columns came with schema version 5; an older file has none (read as not recorded).
    auto query = m_db.prepare(m_version >= 5 ? "SELECT tick, t, loop_period_s, controller_s, latency_s, residual, status, "
                                               "share_messages, shares_lost FROM timing WHERE run_id = ?1 ORDER BY t, tick"
                                             : "SELECT tick, t, loop_period_s, controller_s, latency_s, residual, status, "
                                               "NULL, NULL FROM timing WHERE run_id = ?1 ORDER BY t, tick",
                              what);
    if (!query)
        return query.error();
    SqliteStatement &st = query.value();
    st.bind(1, static_cast<std::int64_t>(runId));
    TimingRecord r;
    int rc = SQLITE_ROW;
    while ((rc = st.step()) == SQLITE_ROW) {
        r.tick = st.columnInt(0);
        r.t = st.columnDouble(1);
        r.loopPeriodS = realOrNaN(st, 2);
        r.controllerS = realOrNaN(st, 3);
        r.latencyS = realOrNaN(st, 4);
        r.residual = realOrNaN(st, 5);
        r.status = st.columnText(6); // a null QString for NULL
        r.shareMessages = st.columnIsNull(7) ? -1 : static_cast<int>(st.columnInt(7));
        r.sharesLost = st.columnIsNull(8) ? -1 : static_cast<int>(st.columnInt(8));
        visit(r);
    }
    if (rc != SQLITE_DONE)
        return m_db.lastError(what);
    return Done{};
}

Result<std::vector<EventRecord>> RunReader::events(qint64 runId)
{
    const QString what = QStringLiteral("reading the events of run %1").arg(runId);
    auto query = m_db.prepare("SELECT t, drone, kind, message FROM events WHERE run_id = ?1 ORDER BY t, id", what);
    if (!query)
        return query.error();
    SqliteStatement &st = query.value();
    st.bind(1, static_cast<std::int64_t>(runId));
    std::vector<EventRecord> out;
    int rc = SQLITE_ROW;
    while ((rc = st.step()) == SQLITE_ROW) {
        EventRecord e;
        e.t = st.columnDouble(0);
        if (!st.columnIsNull(1))
            e.drone = static_cast<int>(st.columnInt(1));
        e.kind = st.columnText(2);
        e.message = st.columnText(3);
        out.push_back(std::move(e));
    }
    if (rc != SQLITE_DONE)
        return m_db.lastError(what);
    return out;
}

Result<std::vector<StoredPacket>> RunReader::radioPackets(qint64 runId)
{
    const QString what = QStringLiteral("reading the radio packets of run %1").arg(runId);
    auto query = m_db.prepare("SELECT t, drone, direction, bytes FROM radio_packets WHERE run_id = ?1 "
                              "ORDER BY t, rowid",
                              what);
    if (!query)
        return query.error();
    SqliteStatement &st = query.value();
    st.bind(1, static_cast<std::int64_t>(runId));
    std::vector<StoredPacket> out;
    int rc = SQLITE_ROW;
    while ((rc = st.step()) == SQLITE_ROW) {
        StoredPacket p;
        p.t = st.columnDouble(0);
        p.drone = static_cast<int>(st.columnInt(1));
        p.direction = st.columnText(2) == QStringLiteral("down") ? PacketDirection::Down : PacketDirection::Up;
        p.bytes = st.columnBlob(3);
        out.push_back(std::move(p));
    }
    if (rc != SQLITE_DONE)
        return m_db.lastError(what);
    return out;
}

Result<std::vector<TelemetryRecord>> RunReader::telemetry(qint64 runId)
{
    const QString what = QStringLiteral("reading the telemetry of run %1").arg(runId);
    if (m_version < 2)
        return std::vector<TelemetryRecord>{}; // the table came with schema version 2
    // Before v4 the reported bits were not stored: all 16 count as reported, as the column said.
    auto query = m_db.prepare(m_version >= 4
            ? "SELECT drone, t, battery_v, link_quality_pct, supervisor_state, supervisor_known FROM telemetry "
              "WHERE run_id = ?1 ORDER BY t, drone"
            : "SELECT drone, t, battery_v, link_quality_pct, supervisor_state, 65535 FROM telemetry "
                              "WHERE run_id = ?1 ORDER BY t, drone",
                              what);
    if (!query)
        return query.error();
    SqliteStatement &st = query.value();
    st.bind(1, static_cast<std::int64_t>(runId));
    std::vector<TelemetryRecord> out;
    int rc = SQLITE_ROW;
    while ((rc = st.step()) == SQLITE_ROW) {
        TelemetryRecord r;
        r.drone = static_cast<int>(st.columnInt(0));
        r.t = st.columnDouble(1);
        r.batteryVoltage = realOrNaN(st, 2);
        r.linkQuality = realOrNaN(st, 3);
        r.supervisorState = st.columnIsNull(4) ? -1 : static_cast<int>(st.columnInt(4));
        r.supervisorKnown = r.supervisorState < 0 || st.columnIsNull(5) ? 0 : static_cast<int>(st.columnInt(5));
        out.push_back(r);
    }
    if (rc != SQLITE_DONE)
        return m_db.lastError(what);
    return out;
}

} // namespace swarm::log
