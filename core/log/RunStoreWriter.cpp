#include "log/RunStoreWriter.h"

#include "log/Schema.h"

#include <sqlite3.h>

#include <cmath>

#include <mutex>

namespace swarm::log {

namespace {

QString isoUtc(const QDateTime &time)
{
    const QDateTime utc = time.isValid() ? time.toUTC() : QDateTime::currentDateTimeUtc();
    return utc.toString(Qt::ISODateWithMs);
}

template <class... Ts>
struct Overloaded : Ts...
{
    using Ts::operator()...;
};
// Aggregate deduction (C++20) is not in clang 14, which builds the sanitizer stage.
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

} // namespace

Result<std::unique_ptr<RunStoreWriter>> RunStoreWriter::open(const QString &path, std::chrono::milliseconds busyTimeout)
{
    // Memory statistics take a global mutex on every sqlite malloc (~6 % of the ingest profile).
    // Only possible before sqlite initialises; if someone else initialised it first, the call
    // fails harmlessly and we run a little slower.
    static std::once_flag sqliteConfigured;
    std::call_once(sqliteConfigured, [] { (void)sqlite3_config(SQLITE_CONFIG_MEMSTATUS, 0); });
    auto db = SqliteConnection::open(path, SqliteConnection::Mode::ReadWriteCreate);
    if (!db)
        return db.error();
    std::unique_ptr<RunStoreWriter> writer(new RunStoreWriter(std::move(db).value()));
    // A write-protected file opens silently read-only; say so now rather than at the first batch.
    if (writer->m_db.isReadOnly())
        return makeError(path, QStringLiteral("the run store is read-only (file or directory not writable)"));
    if (auto configured = writer->configure(busyTimeout); !configured)
        return configured.error();
    if (auto migrated = migrate(writer->m_db); !migrated)
        return migrated.error();
    if (auto prepared = writer->prepareStatements(); !prepared)
        return prepared.error();
    if (auto marked = writer->markStaleRunsAborted(); !marked)
        return marked.error();
    return writer;
}

Status RunStoreWriter::configure(std::chrono::milliseconds busyTimeout)
{
    sqlite3_busy_timeout(m_db.get(), static_cast<int>(busyTimeout.count()));
    auto mode = m_db.prepare("PRAGMA journal_mode = WAL", QStringLiteral("switching to WAL mode"));
    if (!mode)
        return mode.error();
    if (mode.value().step() != SQLITE_ROW || mode.value().columnText(0) != QStringLiteral("wal"))
        return m_db.lastError(QStringLiteral("switching to WAL mode"));
    // NORMAL in WAL mode: a commit survives a process crash; only an OS crash or power loss can
    // lose the last transactions, never corrupt the file.
    if (auto sync = m_db.exec("PRAGMA synchronous = NORMAL", QStringLiteral("setting synchronous")); !sync)
        return sync;
    // 16 MiB page cache and a checkpoint every ~16 MiB of WAL: fewer, larger checkpoints keep the
    // writer above 200k rows/s (docs/run-store.md, Performance).
    if (auto cache = m_db.exec("PRAGMA cache_size = -16384", QStringLiteral("setting the page cache")); !cache)
        return cache;
    if (auto checkpoint = m_db.exec("PRAGMA wal_autocheckpoint = 4096", QStringLiteral("setting the checkpoint interval"));
        !checkpoint)
        return checkpoint;
    return m_db.exec("PRAGMA foreign_keys = ON", QStringLiteral("enabling foreign keys"));
}

Status RunStoreWriter::prepareStatements()
{
    struct Entry
    {
        SqliteStatement *statement;
        const char *sql;
    };
    const Entry entries[] = {
        {&m_begin, "BEGIN IMMEDIATE"},
        {&m_commit, "COMMIT"},
        {&m_rollback, "ROLLBACK"},
        {&m_sample, "INSERT INTO samples (run_id, drone, t, x, y, z, vx, vy, vz, yaw, ref_x, ref_y, ref_z, "
                    "ref_vx, ref_vy, ref_vz, cmd_roll_deg, cmd_pitch_deg, cmd_yaw_rate_dps, cmd_thrust, "
                    "flight_state) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, "
                    "?16, ?17, ?18, ?19, ?20, ?21)"},
        {&m_timing, "INSERT INTO timing (run_id, tick, t, loop_period_s, controller_s, latency_s, residual, "
                    "status, share_messages, shares_lost) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)"},
        {&m_event, "INSERT INTO events (run_id, t, drone, kind, message) VALUES (?1, ?2, ?3, ?4, ?5)"},
        {&m_packet, "INSERT INTO radio_packets (run_id, t, drone, direction, bytes) VALUES (?1, ?2, ?3, ?4, ?5)"},
        {&m_telemetry, "INSERT INTO telemetry (run_id, drone, t, battery_v, link_quality_pct, supervisor_state, supervisor_known) "
                       "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)"},
        {&m_run, "INSERT INTO runs (started_at, mission_name, mission_json, controller, parameters_json, "
                 "software_version, status) VALUES (?1, ?2, ?3, ?4, ?5, ?6, 'running')"},
        {&m_drone, "INSERT INTO drones (run_id, drone, name, uri, rigid_body_id) VALUES (?1, ?2, ?3, ?4, ?5)"},
        {&m_endRun, "UPDATE runs SET status = ?2, ended_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE id = ?1"},
    };
    for (const Entry &entry : entries) {
        auto prepared = m_db.prepare(entry.sql, QStringLiteral("preparing statements"));
        if (!prepared)
            return prepared.error();
        *entry.statement = std::move(prepared).value();
    }
    return Done{};
}

Status RunStoreWriter::markStaleRunsAborted()
{
    // ended_at of a crashed run: its start plus the last sample time, the best evidence left.
    const QString what = QStringLiteral("marking runs left running by a previous process as aborted");
    if (auto begun = m_db.exec("BEGIN IMMEDIATE", what); !begun)
        return begun;
    Status done = m_db.exec(
        "INSERT INTO events (run_id, t, drone, kind, message) "
        "SELECT id, COALESCE((SELECT MAX(t) FROM samples WHERE run_id = runs.id), 0), NULL, 'run.aborted', "
        "'run was still running when the run store was reopened (crash or kill); marked aborted' "
        "FROM runs WHERE status = 'running'",
        what);
    if (done) {
        done = m_db.exec("UPDATE runs SET status = 'aborted', ended_at = strftime('%Y-%m-%dT%H:%M:%fZ', "
                         "julianday(started_at) + COALESCE((SELECT MAX(t) FROM samples WHERE run_id = runs.id), 0)"
                         " / 86400.0) WHERE status = 'running'",
                         what);
        m_abortedOnOpen = sqlite3_changes(m_db.get());
    }
    if (done)
        done = m_db.exec("COMMIT", what);
    if (!done)
        (void)m_db.exec("ROLLBACK", what);
    return done;
}

Status RunStoreWriter::stepDone(SqliteStatement &statement, const QString &what)
{
    const int rc = statement.step();
    Status result = rc == SQLITE_DONE ? Status(Done{}) : Status(m_db.lastError(what));
    statement.reset();
    return result;
}

Status RunStoreWriter::begin() { return stepDone(m_begin, QStringLiteral("starting a batch transaction")); }
Status RunStoreWriter::commit() { return stepDone(m_commit, QStringLiteral("committing a batch")); }

void RunStoreWriter::rollback()
{
    // After SQLITE_FULL sqlite may already have rolled back; the error then is harmless.
    if (!sqlite3_get_autocommit(m_db.get()))
        (void)stepDone(m_rollback, QStringLiteral("rolling back a batch"));
}

Status RunStoreWriter::insert(const QueuedRecord &record)
{
    const std::int64_t run = record.runId;
    return std::visit(
        Overloaded{
            [&](const SampleRecord &s) {
                SqliteStatement &st = m_sample;
                st.bind(1, run);
                st.bind(2, s.drone);
                st.bind(3, s.t);
                for (int i = 0; i < 3; ++i) {
                    const auto k = static_cast<std::size_t>(i);
                    st.bind(4 + i, s.position[k]);
                    st.bind(7 + i, s.velocity[k]);
                    st.bind(11 + i, s.referencePosition[k]);
                    st.bind(14 + i, s.referenceVelocity[k]);
                }
                st.bind(10, s.yaw);
                st.bind(17, s.rollDeg);
                st.bind(18, s.pitchDeg);
                st.bind(19, s.yawRateDegPerS);
                st.bind(20, static_cast<int>(s.thrust));
                if (s.flightStateKnown)
                    st.bind(21, flightStateCode(s.flightState));
                else
                    st.bindNull(21);
                return stepDone(st, QStringLiteral("writing a sample"));
            },
            [&](const TimingRecord &r) {
                SqliteStatement &st = m_timing;
                st.bind(1, run);
                st.bind(2, static_cast<std::int64_t>(r.tick));
                st.bind(3, r.t);
                st.bind(4, r.loopPeriodS);
                st.bind(5, r.controllerS);
                st.bind(6, r.latencyS);
                st.bind(7, r.residual);
                st.bind(8, r.status);
                st.bind(9, r.shareMessages);
                st.bind(10, r.sharesLost);
                return stepDone(st, QStringLiteral("writing a timing row"));
            },
            [&](const EventRecord &e) { return insertEvent(run, e); },
            [&](const RadioPacketRecord &p) {
                SqliteStatement &st = m_packet;
                st.bind(1, run);
                st.bind(2, p.t);
                st.bind(3, p.drone);
                st.bindText(4, p.direction == PacketDirection::Up ? "up" : "down");
                st.bindBlob(5, p.bytes.data(), p.size);
                return stepDone(st, QStringLiteral("writing a radio packet"));
            },
            [&](const TelemetryRecord &r) {
                SqliteStatement &st = m_telemetry;
                st.bind(1, run);
                st.bind(2, r.drone);
                st.bind(3, r.t);
                if (std::isnan(r.batteryVoltage))
                    st.bindNull(4);
                else
                    st.bind(4, r.batteryVoltage);
                st.bind(5, r.linkQuality);
                if (r.supervisorState < 0) {
                    st.bindNull(6);
                    st.bindNull(7);
                } else {
                    st.bind(6, r.supervisorState);
                    st.bind(7, r.supervisorKnown);
                }
                return stepDone(st, QStringLiteral("writing a telemetry row"));
            },
        },
        record.payload);
}

Status RunStoreWriter::insertEvent(qint64 runId, const EventRecord &event)
{
    SqliteStatement &st = m_event;
    if (runId > 0)
        st.bind(1, static_cast<std::int64_t>(runId));
    else
        st.bindNull(1);
    st.bind(2, event.t);
    if (event.drone)
        st.bind(3, *event.drone);
    else
        st.bindNull(3);
    st.bind(4, event.kind.isNull() ? QStringLiteral("") : event.kind);
    st.bind(5, event.message);
    return stepDone(st, QStringLiteral("writing an event"));
}

Result<qint64> RunStoreWriter::insertRun(const RunInfo &info, const std::vector<DroneInfo> &drones)
{
    if (auto begun = stepDone(m_begin, QStringLiteral("starting a run")); !begun)
        return begun.error();
    m_run.bind(1, isoUtc(info.startedAt));
    m_run.bind(2, info.missionName.isNull() ? QStringLiteral("") : info.missionName);
    m_run.bind(3, info.missionJson);
    m_run.bind(4, info.controller);
    m_run.bind(5, info.parametersJson);
    m_run.bind(6, info.softwareVersion);
    Status done = stepDone(m_run, QStringLiteral("starting a run"));
    const qint64 runId = sqlite3_last_insert_rowid(m_db.get());
    for (const DroneInfo &drone : drones) {
        if (!done)
            break;
        m_drone.bind(1, static_cast<std::int64_t>(runId));
        m_drone.bind(2, drone.index);
        m_drone.bind(3, drone.name);
        m_drone.bind(4, drone.uri);
        if (drone.rigidBodyId >= 0)
            m_drone.bind(5, drone.rigidBodyId);
        else
            m_drone.bindNull(5);
        done = stepDone(m_drone, QStringLiteral("writing drone %1 of the run").arg(drone.index));
    }
    if (done)
        done = commit();
    if (!done) {
        rollback();
        return done.error();
    }
    return runId;
}

Status RunStoreWriter::endRun(qint64 runId, RunStatus status)
{
    if (auto begun = stepDone(m_begin, QStringLiteral("ending a run")); !begun)
        return begun;
    m_endRun.bind(1, static_cast<std::int64_t>(runId));
    m_endRun.bindText(2, runStatusName(status));
    Status done = stepDone(m_endRun, QStringLiteral("ending run %1").arg(runId));
    if (done)
        done = commit();
    if (!done)
        rollback();
    return done;
}

} // namespace swarm::log
