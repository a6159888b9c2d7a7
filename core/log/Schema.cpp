#include "log/Schema.h"

#include "log/SqliteConnection.h"

#include <sqlite3.h>

#include <array>

namespace swarm::log {

namespace {

// v1: the tables of docs/run-store.md. Column units are in the document and in the comments,
// which sqlite3's ".schema" shows to a user without our code.
constexpr const char *schemaV1 = R"sql(
CREATE TABLE flight_states (
    id   INTEGER PRIMARY KEY,      -- code stored in samples.flight_state
    name TEXT NOT NULL UNIQUE
);
INSERT INTO flight_states (id, name) VALUES
    (0, 'idle'), (1, 'armed'), (2, 'taking_off'), (3, 'hovering'),
    (4, 'formation'), (5, 'landing'), (6, 'landed'), (7, 'emergency');

CREATE TABLE runs (
    id               INTEGER PRIMARY KEY,
    started_at       TEXT NOT NULL,          -- ISO-8601 UTC, e.g. 2026-12-14T18:43:34.123Z
    mission_name     TEXT NOT NULL,
    mission_json     TEXT,                   -- the mission file as flown
    controller       TEXT,                   -- e.g. 'cgmres-mpc'
    parameters_json  TEXT,                   -- controller and engine parameters
    software_version TEXT,
    status           TEXT NOT NULL DEFAULT 'running'
                     CHECK (status IN ('running', 'finished', 'aborted')),
    ended_at         TEXT                    -- ISO-8601 UTC; NULL while running
);

CREATE TABLE drones (
    run_id        INTEGER NOT NULL REFERENCES runs(id),
    drone         INTEGER NOT NULL,          -- 0-based index used by samples/events/radio_packets
    name          TEXT,
    uri           TEXT,                      -- radio URI
    rigid_body_id INTEGER,                   -- mocap rigid body id, NULL if none
    PRIMARY KEY (run_id, drone)
);

CREATE TABLE samples (
    run_id  INTEGER NOT NULL REFERENCES runs(id),
    drone   INTEGER NOT NULL,
    t       REAL NOT NULL,                   -- s since run start
    x REAL, y REAL, z REAL,                  -- estimated position, m (world, z up)
    vx REAL, vy REAL, vz REAL,               -- estimated velocity, m/s
    yaw REAL,                                -- rad
    ref_x REAL, ref_y REAL, ref_z REAL,      -- reference position, m
    ref_vx REAL, ref_vy REAL, ref_vz REAL,   -- reference velocity, m/s
    cmd_roll_deg REAL,                       -- commanded roll, deg (as sent over CRTP)
    cmd_pitch_deg REAL,                      -- commanded pitch, deg
    cmd_yaw_rate_dps REAL,                   -- commanded yaw rate, deg/s
    cmd_thrust INTEGER,                      -- commanded thrust, 0..65535
    flight_state INTEGER REFERENCES flight_states(id)
);
CREATE INDEX samples_run_t ON samples (run_id, t);

CREATE TABLE timing (
    run_id        INTEGER NOT NULL REFERENCES runs(id),
    tick          INTEGER NOT NULL,          -- control tick number from 0
    t             REAL NOT NULL,             -- s since run start
    loop_period_s REAL,                      -- measured period since previous tick, s
    controller_s  REAL,                      -- controller step time, s
    latency_s     REAL,                      -- mocap frame age at setpoint send, s
    residual      REAL,                      -- solver optimality residual
    status        TEXT                       -- solver status, e.g. 'ok'
);
CREATE INDEX timing_run_t ON timing (run_id, t);

CREATE TABLE events (
    id      INTEGER PRIMARY KEY,
    run_id  INTEGER REFERENCES runs(id),     -- NULL for events outside any run
    t       REAL NOT NULL,                   -- s since run start
    drone   INTEGER,                         -- NULL for swarm-wide events
    kind    TEXT NOT NULL,                   -- e.g. 'safety.geofence', 'log.dropped'
    message TEXT
);
CREATE INDEX events_run_t ON events (run_id, t);

CREATE TABLE radio_packets (
    run_id    INTEGER NOT NULL REFERENCES runs(id),
    t         REAL NOT NULL,                 -- s since run start
    drone     INTEGER NOT NULL,
    direction TEXT NOT NULL CHECK (direction IN ('up', 'down')),  -- up = PC to drone
    bytes     BLOB NOT NULL                  -- CRTP packet incl. header byte
);
CREATE INDEX radio_packets_run_t ON radio_packets (run_id, t);
)sql";

// v2: the engine's flight states (connecting, ready instead of armed, lost) and per-drone
// onboard telemetry.
constexpr const char *schemaV2 = R"sql(
UPDATE flight_states SET name = 'ready' WHERE id = 1;
INSERT INTO flight_states (id, name) VALUES (8, 'connecting'), (9, 'lost');

CREATE TABLE telemetry (
    run_id           INTEGER NOT NULL REFERENCES runs(id),
    drone            INTEGER NOT NULL,
    t                REAL NOT NULL,          -- s since run start
    battery_v        REAL,                   -- pm.vbat, V; NULL until the log block streams
    link_quality_pct REAL,                   -- acked share of recent packets, %
    supervisor_state INTEGER                 -- supervisor.info code; NULL when unknown
);
CREATE INDEX telemetry_run_t ON telemetry (run_id, t);
)sql";

// v3: a drone that came down without a controlled landing is "crashed", not "landed".
constexpr const char *schemaV3 = R"sql(
INSERT INTO flight_states (id, name) VALUES (10, 'crashed');
)sql";

// v4: which bits of supervisor_state the drone reported. The field grew with the firmware
// (arming bits 2023.06, locked 2023.10, crashed 2024.2; u8 before 16 bits): a 0 in a bit the
// drone does not have is "unknown", not "clear".
constexpr const char *schemaV4 = R"sql(
ALTER TABLE telemetry ADD COLUMN supervisor_known INTEGER; -- mask of the reported bits; NULL when unknown
)sql";

// v5: the controller comparison study (docs/study.md): which runs a study flew and the cell each
// one is, and the decentralized controller's share messages per tick. Older timing rows keep
// NULL there (not recorded); a controller that exchanges nothing writes 0.
constexpr const char *schemaV5 = R"sql(
CREATE TABLE studies (
    id         INTEGER PRIMARY KEY,
    name       TEXT NOT NULL,
    started_at TEXT NOT NULL,                -- ISO-8601 UTC
    command    TEXT,                         -- the command line that ran it
    status     TEXT NOT NULL DEFAULT 'running'
               CHECK (status IN ('running', 'finished', 'aborted'))
);

CREATE TABLE study_runs (
    study_id   INTEGER NOT NULL REFERENCES studies(id),
    run_id     INTEGER NOT NULL UNIQUE REFERENCES runs(id),  -- a run flies one cell of one study
    mission    TEXT NOT NULL,                -- the mission's name
    controller TEXT NOT NULL,                -- controller kind, e.g. 'decentralized_mpc'
    drones     INTEGER NOT NULL CHECK (drones > 0),
    seed       INTEGER NOT NULL,             -- the cell's seed (a uint64 stored as its int64 bits)
    faults     INTEGER NOT NULL CHECK (faults IN (0, 1))   -- 1: with the study's faults
);
CREATE INDEX study_runs_study ON study_runs (study_id);

ALTER TABLE timing ADD COLUMN share_messages INTEGER; -- state shares sent this tick; NULL when not recorded
ALTER TABLE timing ADD COLUMN shares_lost INTEGER;    -- of them lost this tick; NULL when not recorded
)sql";

constexpr std::array<Migration, 5> migrations{{
    {1, "initial run store schema", schemaV1},
    {2, "engine flight states and onboard telemetry", schemaV2},
    {3, "the crashed flight state", schemaV3},
    {4, "the reported bits of supervisor.info", schemaV4},
    {5, "comparison studies and the share messages per tick", schemaV5},
}};

constexpr const char *createVersionTable =
    "CREATE TABLE IF NOT EXISTS schema_version ("
    " version INTEGER NOT NULL PRIMARY KEY,"
    " applied_at TEXT NOT NULL,"      // ISO-8601 UTC
    " description TEXT)";

} // namespace

std::span<const Migration> builtInMigrations() { return migrations; }

int currentSchemaVersion() { return migrations.back().toVersion; }

Result<int> schemaVersion(SqliteConnection &db)
{
    auto exists = db.prepare("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'schema_version'",
                             QStringLiteral("reading the schema version"));
    if (!exists)
        return exists.error();
    if (exists.value().step() != SQLITE_ROW)
        return 0;
    auto query = db.prepare("SELECT COALESCE(MAX(version), 0) FROM schema_version",
                            QStringLiteral("reading the schema version"));
    if (!query)
        return query.error();
    if (query.value().step() != SQLITE_ROW)
        return db.lastError(QStringLiteral("reading the schema version"));
    return static_cast<int>(query.value().columnInt(0));
}

Status migrate(SqliteConnection &db, std::span<const Migration> steps)
{
    auto version = schemaVersion(db);
    if (!version)
        return version.error();
    const int latest = steps.empty() ? 0 : steps.back().toVersion;
    if (version.value() > latest) {
        return makeError(db.path(), QStringLiteral("schema version %1 is newer than this build knows (%2); "
                                                   "open it with a newer SwarmStation")
                                        .arg(version.value())
                                        .arg(latest));
    }
    for (const Migration &step : steps) {
        if (step.toVersion <= version.value())
            continue;
        const QString what = QStringLiteral("migrating the schema to version %1").arg(step.toVersion);
        // IMMEDIATE takes the write lock first, so two processes cannot both migrate.
        if (auto begun = db.exec("BEGIN IMMEDIATE", what); !begun)
            return begun;
        // Another connection may have migrated between the version read above and the lock (the
        // parallel cells of a study open one fresh file at once): read it again under the lock.
        auto locked = schemaVersion(db);
        if (!locked) {
            (void)db.exec("ROLLBACK", what);
            return locked.error();
        }
        if (locked.value() >= step.toVersion) {
            if (auto committed = db.exec("COMMIT", what); !committed)
                return committed;
            continue;
        }
        Status applied = db.exec(createVersionTable, what);
        if (applied)
            applied = db.exec(step.sql, what);
        if (applied) {
            auto record = db.prepare("INSERT INTO schema_version (version, applied_at, description) "
                                     "VALUES (?1, strftime('%Y-%m-%dT%H:%M:%fZ', 'now'), ?2)",
                                     what);
            if (!record) {
                applied = record.error();
            } else {
                record.value().bind(1, step.toVersion);
                record.value().bindText(2, step.description);
                if (record.value().step() != SQLITE_DONE)
                    applied = db.lastError(what);
            }
        }
        if (applied) {
            const QByteArray pragma = "PRAGMA user_version = " + QByteArray::number(step.toVersion);
            applied = db.exec(pragma.constData(), what);
        }
        if (applied)
            applied = db.exec("COMMIT", what);
        if (!applied) {
            (void)db.exec("ROLLBACK", what);
            return applied;
        }
    }
    return Done{};
}

} // namespace swarm::log
