#include "log/MetricsTicks.h"

#include <sqlite3.h>

#include <cmath>

namespace swarm::log::metrics {

DroneSlots::DroneSlots(std::vector<DroneInfo> drones) : m_drones(std::move(drones))
{
    for (std::size_t slot = 0; slot < m_drones.size(); ++slot)
        m_slotOfDrone.emplace(m_drones[slot].index, slot);
}

std::size_t DroneSlots::slotOf(int drone)
{
    const auto found = m_slotOfDrone.find(drone);
    if (found != m_slotOfDrone.end())
        return found->second;
    DroneInfo info;
    info.index = drone;
    m_drones.push_back(info);
    m_slotOfDrone.emplace(drone, m_drones.size() - 1);
    return m_drones.size() - 1;
}

bool TickDrone::airborne() const
{
    if (!present || !stateKnown)
        return false;
    switch (state) {
    case FlightState::TakingOff:
    case FlightState::Hovering:
    case FlightState::Formation:
    case FlightState::Landing:
        return true;
    default:
        return false;
    }
}

Result<qint64> scanTicks(SqliteConnection &db, qint64 runId, DroneSlots &droneSlots,
                         const std::function<void(const MetricsTick &)> &onTick)
{
    // Only the columns the metrics need, straight from SQLite, so a NULL stays distinguishable
    // from 0.0 (RunReader::samples() reads NULL as 0).
    const QString what = QStringLiteral("reading the samples of run %1").arg(runId);
    auto query = db.prepare("SELECT drone, t, x, y, z, ref_x, ref_y, ref_z, flight_state FROM samples "
                            "WHERE run_id = ?1 ORDER BY t, drone",
                            what);
    if (!query)
        return query.error();
    SqliteStatement &st = query.value();
    st.bind(1, static_cast<std::int64_t>(runId));

    MetricsTick tick;
    bool open = false;
    qint64 rows = 0;
    const auto emitTick = [&] {
        if (open)
            onTick(tick);
        open = false;
    };

    int rc = SQLITE_ROW;
    while ((rc = st.step()) == SQLITE_ROW) {
        ++rows;
        const double t = st.columnDouble(1);
        if (open && std::abs(t - tick.t) > kSameTickTolerance)
            emitTick();
        const std::size_t slot = droneSlots.slotOf(static_cast<int>(st.columnInt(0)));
        if (!open) {
            tick.t = t;
            tick.drones.assign(droneSlots.size(), TickDrone{});
            open = true;
        } else if (tick.drones.size() < droneSlots.size()) {
            tick.drones.resize(droneSlots.size());
        }

        TickDrone &d = tick.drones[slot];
        d = TickDrone{};
        d.present = true;
        d.stateKnown = !st.columnIsNull(8);
        d.state = static_cast<FlightState>(st.columnInt(8));
        d.hasPosition = true;
        for (int c = 2; c <= 7; ++c)
            d.hasPosition = d.hasPosition && !st.columnIsNull(c);
        if (d.hasPosition) {
            double squared = 0.0;
            for (int i = 0; i < 3; ++i) {
                const auto k = static_cast<std::size_t>(i);
                d.position[k] = st.columnDouble(2 + i);
                const double e = d.position[k] - st.columnDouble(5 + i);
                squared += e * e;
            }
            d.deviation = std::sqrt(squared);
            d.hasPosition = std::isfinite(d.deviation);
        }
    }
    if (rc != SQLITE_DONE)
        return db.lastError(what);
    emitTick();
    return rows;
}

} // namespace swarm::log::metrics
