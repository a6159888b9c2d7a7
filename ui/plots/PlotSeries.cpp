#include "plots/PlotSeries.h"

#include "engine/EngineSettings.h"

#include <cassert>
#include <cmath>
#include <limits>

namespace swarm::ui {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
} // namespace

const SeriesInfo &seriesInfo(PlotSeries series)
{
    // Index order is the enum's.
    static const std::array<SeriesInfo, kPlotSeriesCount> info = {{
        {QStringLiteral("Position x"), QStringLiteral("x [m]"), QStringLiteral("x"), true, true, false, false, 0.2, true},
        {QStringLiteral("Position y"), QStringLiteral("y [m]"), QStringLiteral("y"), true, true, false, false, 0.2, true},
        {QStringLiteral("Position z"), QStringLiteral("z [m]"), QStringLiteral("z"), true, true, false, false, 0.2, true},
        {QStringLiteral("Formation deviation"), QStringLiteral("deviation [m]"), QStringLiteral("deviation"), true, false,
         false, true, 0.05, true},
        {QStringLiteral("Roll command"), QStringLiteral("roll [°]"), QStringLiteral("roll"), true, false, false, false, 2.0,
         false},
        {QStringLiteral("Pitch command"), QStringLiteral("pitch [°]"), QStringLiteral("pitch"), true, false, false, false,
         2.0, false},
        {QStringLiteral("Yaw rate command"), QStringLiteral("yaw rate [°/s]"), QStringLiteral("yawRate"), true, false, false,
         false, 5.0, false},
        {QStringLiteral("Thrust command"), QStringLiteral("thrust [%]"), QStringLiteral("thrust"), true, false, false, false,
         5.0, false},
        {QStringLiteral("Battery voltage"), QStringLiteral("battery [V]"), QStringLiteral("battery"), true, false, false,
         false, 0.2, true},
        {QStringLiteral("Link quality"), QStringLiteral("link quality [%]"), QStringLiteral("linkQuality"), true, false,
         false, false, 10.0, true},
        {QStringLiteral("Controller time"), QStringLiteral("controller [ms]"), QStringLiteral("controllerTime"), false, false,
         false, true, 0.01, true},
        {QStringLiteral("Optimality residual"), QStringLiteral("residual"), QStringLiteral("residual"), false, false, true,
         false, 0.0, false},
        // The nominal period is the engine's (docs/engine.md: one tick every 10 ms); no mission
        // file sets another.
        {QStringLiteral("Loop period"), QStringLiteral("loop period [ms]"), QStringLiteral("loopPeriod"), false, false, false,
         false, 1.0, true, 1e3 * engine::EngineSettings{}.controlPeriod},
    }};
    const auto i = static_cast<std::size_t>(series);
    assert(i < info.size());
    return info[i];
}

double droneValue(PlotSeries series, const engine::DroneSample &drone, const engine::DroneTelemetry &telemetry)
{
    const bool current = drone.estimate.valid && drone.tracked;
    // An idle drone is not talking to the station (docs/engine.md, the flight states): the
    // telemetry it last sent is stale.
    const bool connected = drone.state != engine::FlightState::Idle;
    const Eigen::Vector3d &p = drone.estimate.position;
    switch (series) {
    case PlotSeries::PositionX: return current ? p.x() : kNaN;
    case PlotSeries::PositionY: return current ? p.y() : kNaN;
    case PlotSeries::PositionZ: return current ? p.z() : kNaN;
    case PlotSeries::Deviation: return current ? (p - drone.referencePosition).norm() : kNaN;
    // Commands are what left for the radio, current or not.
    case PlotSeries::Roll: return drone.setpoint.roll;
    case PlotSeries::Pitch: return drone.setpoint.pitch;
    case PlotSeries::YawRate: return drone.setpoint.yawRate;
    case PlotSeries::Thrust: return 100.0 * drone.setpoint.thrust / 65535.0; // CRTP: 16-bit full scale
    // NaN until the log block streams (engine::DroneTelemetry); 0 V is a snapshot's slot before
    // the drone's first telemetry record, never a measurement.
    case PlotSeries::BatteryVoltage:
        return connected && std::isfinite(telemetry.batteryVoltage) && telemetry.batteryVoltage > 0.0 ? telemetry.batteryVoltage : kNaN;
    case PlotSeries::LinkQuality: return connected ? telemetry.linkQuality : kNaN;
    case PlotSeries::ControllerTime:
    case PlotSeries::Residual:
    case PlotSeries::LoopPeriod: break;
    }
    return kNaN;
}

double referenceValue(PlotSeries series, const engine::DroneSample &drone)
{
    switch (series) {
    case PlotSeries::PositionX: return drone.referencePosition.x();
    case PlotSeries::PositionY: return drone.referencePosition.y();
    case PlotSeries::PositionZ: return drone.referencePosition.z();
    default: return kNaN;
    }
}

double timingValue(PlotSeries series, const engine::TickTiming &timing)
{
    switch (series) {
    case PlotSeries::ControllerTime: return 1e3 * timing.controllerTime;
    case PlotSeries::Residual: return timing.residual > 0.0 ? timing.residual : kNaN;
    case PlotSeries::LoopPeriod: return 1e3 * timing.loopPeriod;
    default: return kNaN;
    }
}

} // namespace swarm::ui
