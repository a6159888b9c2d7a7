#pragma once

// A synthetic flight written through the real RunStore, with every table the report reads:
// four drones on the ground, take-off, hover, a square formation flying a figure-eight, landing.
// Positions follow their references with a first-order lag plus noise, so the plots look like a
// flight and the metrics find one formation episode. Deterministic (fixed seed).

#include "log/RunRecords.h"
#include "log/RunStore.h"

#include <QString>
#include <QtTest>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace swarm::report::test {

struct SyntheticRunOptions
{
    QString mission = QStringLiteral("square-figure-eight");
    QString parametersJson = QStringLiteral(R"({"mpc":{"collisionRadius":0.3,"speedReference":false},"control_rate_hz":100})");
    int drones = 4;
    double duration = 34.0;   ///< s; the phases below are scaled to it
    double trackingLag = 0.12; ///< s, first-order lag of the position behind its reference
    double stopAt = -1.0;     ///< s; > 0: the recording stops there (an aborted flight)
    bool timing = true, radio = true, telemetry = true, events = true;
    log::RunStatus status = log::RunStatus::Finished;
    unsigned seed = 7;
};

inline std::vector<log::DroneInfo> syntheticDrones(int count)
{
    std::vector<log::DroneInfo> drones;
    for (int i = 0; i < count; ++i)
        drones.push_back(log::DroneInfo{i, QStringLiteral("cf%1").arg(i), QStringLiteral("radio://0/80/2M/E7E7E7E70%1").arg(i), 10 + i});
    return drones;
}

/// Writes one run into `store` (already open) and returns its id, or 0 on failure.
inline qint64 writeSyntheticRun(log::RunStore &store, const SyntheticRunOptions &o)
{
    using log::FlightState;
    log::RunInfo info;
    info.startedAt = QDateTime::fromString(QStringLiteral("2026-12-14T18:00:00.125Z"), Qt::ISODateWithMs);
    info.missionName = o.mission;
    info.missionJson = QStringLiteral(R"({"formation":"square","side_m":0.8})");
    info.controller = QStringLiteral("cgmres-mpc");
    info.parametersJson = o.parametersJson;
    info.softwareVersion = QStringLiteral("0.1.0-test");
    auto run = store.startRun(info, syntheticDrones(o.drones));
    if (!run)
        return 0;

    std::mt19937 rng(o.seed);
    std::normal_distribution<double> unit(0.0, 1.0);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    const double dt = 0.01;
    const double s = o.duration / 34.0; // phase scale
    const double takeoff = 2.0 * s, hover = 5.0 * s, formation = 8.0 * s, landing = 28.0 * s, landed = 32.0 * s;

    struct Drone
    {
        std::array<double, 3> pad{}, p{}, v{};
        double yaw = 0.0;
        double link = 99.0; ///< %, a bounded random walk
    };
    std::vector<Drone> drones(static_cast<std::size_t>(o.drones));
    for (int i = 0; i < o.drones; ++i) {
        Drone &d = drones[static_cast<std::size_t>(i)];
        d.pad = {-0.6 + 0.4 * (i % 4), -0.4 + 0.8 * (i / 4), 0.0};
        d.p = d.pad;
        d.yaw = 0.05 * (i - 1.5);
    }
    const auto ticks = static_cast<qint64>((o.stopAt > 0.0 ? std::min(o.stopAt, o.duration) : o.duration) / dt);
    for (qint64 k = 0; k < ticks; ++k) {
        const double t = static_cast<double>(k) * dt;
        for (int i = 0; i < o.drones; ++i) {
            Drone &d = drones[static_cast<std::size_t>(i)];
            FlightState state = FlightState::Ready;
            std::array<double, 3> ref = d.pad;
            if (t >= landed) {
                state = FlightState::Landed;
            } else if (t >= landing) {
                state = FlightState::Landing;
                const double a = std::min((t - landing) / (3.0 * s), 1.0);
                ref = {d.pad[0], d.pad[1], 1.0 * (1.0 - a)};
            } else if (t >= formation) {
                state = FlightState::InFormation;
                // Square slots (side 0.8 m) around a centre flying a figure-eight.
                const double phase = 2.0 * std::numbers::pi * (t - formation) / (landing - formation);
                const double cx = 0.6 * std::sin(phase), cy = 0.3 * std::sin(2.0 * phase);
                const double angle = std::numbers::pi / 4.0 + i * std::numbers::pi / 2.0;
                ref = {cx + 0.4 * std::sqrt(2.0) * std::cos(angle), cy + 0.4 * std::sqrt(2.0) * std::sin(angle), 1.0};
            } else if (t >= hover) {
                state = FlightState::Hovering;
                ref = {d.pad[0], d.pad[1], 1.0};
            } else if (t >= takeoff) {
                state = FlightState::TakingOff;
                ref = {d.pad[0], d.pad[1], std::min((t - takeoff) / (2.0 * s), 1.0)};
            }
            const bool flying = state != FlightState::Ready && state != FlightState::Landed;
            for (std::size_t a = 0; a < 3; ++a) {
                const double previous = d.p[a];
                if (flying)
                    d.p[a] += (ref[a] - d.p[a]) * dt / o.trackingLag + 0.0006 * unit(rng);
                else
                    d.p[a] = (state == FlightState::Landed ? d.p[a] : d.pad[a]) + 0.0003 * unit(rng);
                d.v[a] = (d.p[a] - previous) / dt;
            }
            const double yawRate = flying ? -2.0 * d.yaw + 0.05 * unit(rng) : 0.0; // rad/s
            d.yaw += yawRate * dt;

            log::SampleRecord r;
            r.drone = i;
            r.t = t;
            r.position = d.p;
            r.velocity = d.v;
            r.yaw = d.yaw;
            r.referencePosition = ref;
            r.rollDeg = flying ? 2.0 * unit(rng) : 0.0;
            r.pitchDeg = flying ? 2.0 * unit(rng) : 0.0;
            r.yawRateDegPerS = yawRate * 180.0 / std::numbers::pi;
            r.thrust = static_cast<std::uint16_t>(flying ? 38000 + static_cast<int>(500.0 * unit(rng)) : 0);
            r.flightState = state;
            store.record(r);

            if (o.radio) {
                const std::uint8_t setpoint[] = {0x30, 0x00, 0x00, 0x20, 0x40, 0x00, 0x00, 0xa0, 0xc0, 0x00, 0x00, 0x98, 0x94};
                const double up = t + 0.0005 + 0.0002 * i;
                store.record(log::RadioPacketRecord::make(up, i, log::PacketDirection::Up, setpoint, sizeof setpoint));
                if (uniform(rng) > 0.01) { // 1 % of the acks are lost
                    const std::uint8_t ack[] = {0xff};
                    const double delay = 0.0012 + 0.0015 * uniform(rng) + (uniform(rng) < 0.02 ? 0.004 : 0.0);
                    store.record(log::RadioPacketRecord::make(up + delay, i, log::PacketDirection::Down, ack, sizeof ack));
                }
            }
            if (o.telemetry && k % 10 == 0) {
                const double battery = k < 50 ? std::nan("") : 4.15 - 0.35 * t / o.duration - (flying ? 0.25 : 0.0) + 0.01 * unit(rng);
                d.link = std::clamp(d.link + 0.6 * unit(rng) + 0.05 * (98.0 - d.link), 85.0, 100.0);
                store.record(log::TelemetryRecord{i, t, battery, d.link, flying ? 3 : 1});
            }
        }
        if (o.timing) {
            double controller = 0.0025 + 0.0003 * unit(rng);
            if (uniform(rng) < 0.01)
                controller += 0.004;
            const double period = k == 0 ? 0.0 : dt + 0.00015 * unit(rng);
            const double latency = 0.004 + 0.008 * uniform(rng);
            store.record(log::TimingRecord{k, t, period, controller, latency, 1e-4 * uniform(rng),
                                           uniform(rng) < 0.002 ? QStringLiteral("max_iter") : QStringLiteral("ok")});
        }
        if (k % 500 == 499)
            if (!store.flush()) // stay well inside the queue's capacity
                return 0;
    }
    if (o.events) {
        store.record(log::EventRecord{0.0, std::nullopt, QStringLiteral("mission.start"), o.mission});
        store.record(log::EventRecord{takeoff, std::nullopt, QStringLiteral("mission.phase"), QStringLiteral("takeoff")});
        store.record(log::EventRecord{formation, std::nullopt, QStringLiteral("mission.phase"), QStringLiteral("go_to_formation square")});
        store.record(log::EventRecord{20.0 * s, 2, QStringLiteral("safety.geofence"), QStringLiteral("cf2 0.12 m from the fence")});
        store.record(log::EventRecord{25.0 * s, std::nullopt, QStringLiteral("safety.battery"), QStringLiteral("cf1 below 3.5 V under load")});
        store.record(log::EventRecord{landing, std::nullopt, QStringLiteral("mission.phase"), QStringLiteral("land")});
    }
    if (!store.flush() || !store.finishRun(o.status))
        return 0;
    return run.value();
}

} // namespace swarm::report::test
