#pragma once

// Helpers shared by the run store tests: fixtures of realistic records and a second sqlite
// connection to play "another process".

#include "log/RunRecords.h"

#include <QString>

#include <sqlite3.h>

#include <cmath>
#include <vector>

namespace swarm::log::test {

inline SampleRecord makeSample(int drone, double t)
{
    SampleRecord s;
    s.drone = drone;
    s.t = t;
    const double phase = 0.5 * drone;
    s.position = {std::cos(t + phase), std::sin(t + phase), 1.0 + 0.01 * drone};
    s.velocity = {-std::sin(t + phase), std::cos(t + phase), 0.0};
    s.yaw = 0.25 * t;
    s.referencePosition = {std::cos(t + phase) + 0.01, std::sin(t + phase) - 0.02, 1.0};
    s.referenceVelocity = {-std::sin(t + phase), std::cos(t + phase), 0.001};
    s.rollDeg = 2.5 + drone;
    s.pitchDeg = -1.25;
    s.yawRateDegPerS = 12.0;
    s.thrust = static_cast<std::uint16_t>(36000 + drone);
    s.flightState = FlightState::InFormation;
    return s;
}

inline std::vector<DroneInfo> makeDrones(int count)
{
    std::vector<DroneInfo> drones;
    for (int i = 0; i < count; ++i)
        drones.push_back(DroneInfo{i, QStringLiteral("cf%1").arg(i),
                                   QStringLiteral("radio://0/80/2M/E7E7E7E70%1").arg(i), 10 + i});
    return drones;
}

inline RunInfo makeRunInfo(const QString &mission)
{
    RunInfo info;
    info.startedAt = QDateTime::fromString(QStringLiteral("2026-12-14T18:00:00.125Z"), Qt::ISODateWithMs);
    info.missionName = mission;
    info.missionJson = QStringLiteral(R"({"formation":"square","side_m":1.0})");
    info.controller = QStringLiteral("cgmres-mpc");
    info.parametersJson = QStringLiteral(R"({"horizon":10,"dt_s":0.01})");
    info.softwareVersion = QStringLiteral("0.1.0-test");
    return info;
}

/// A raw connection for the test itself (the "other process").
class RawDb
{
public:
    explicit RawDb(const QString &path)
    {
        sqlite3_open_v2(path.toUtf8().constData(), &m_db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
    }
    ~RawDb() { sqlite3_close_v2(m_db); }
    RawDb(const RawDb &) = delete;
    RawDb &operator=(const RawDb &) = delete;

    int exec(const char *sql) { return sqlite3_exec(m_db, sql, nullptr, nullptr, nullptr); }
    qint64 scalar(const char *sql)
    {
        sqlite3_stmt *st = nullptr;
        qint64 value = -1;
        if (sqlite3_prepare_v2(m_db, sql, -1, &st, nullptr) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW)
            value = sqlite3_column_int64(st, 0);
        sqlite3_finalize(st);
        return value;
    }
    QString text(const char *sql)
    {
        sqlite3_stmt *st = nullptr;
        QString value;
        if (sqlite3_prepare_v2(m_db, sql, -1, &st, nullptr) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW)
            value = QString::fromUtf8(reinterpret_cast<const char *>(sqlite3_column_text(st, 0)));
        sqlite3_finalize(st);
        return value;
    }

private:
    sqlite3 *m_db = nullptr;
};

} // namespace swarm::log::test
