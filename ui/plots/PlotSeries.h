#pragma once

#include "engine/EngineObserver.h"

#include <QString>

#include <array>
#include <limits>

namespace swarm::ui {

/// The quantities the live plots can show, one axis rect each (issue 5, "Live plots").
enum class PlotSeries {
    PositionX,      ///< estimate and reference, per drone
    PositionY,
    PositionZ,
    Deviation,      ///< |p - p_ref|, per drone
    Roll,           ///< commanded, per drone
    Pitch,
    YawRate,
    Thrust,
    BatteryVoltage, ///< onboard telemetry, per drone
    LinkQuality,    ///< acked share of recent packets, per drone
    ControllerTime, ///< swarm-wide: one formation controller
    Residual,
    LoopPeriod,
};

constexpr int kPlotSeriesCount = 13;
constexpr std::array<PlotSeries, kPlotSeriesCount> kAllPlotSeries = {
    PlotSeries::PositionX,      PlotSeries::PositionY,   PlotSeries::PositionZ,      PlotSeries::Deviation,
    PlotSeries::Roll,           PlotSeries::Pitch,       PlotSeries::YawRate,        PlotSeries::Thrust,
    PlotSeries::BatteryVoltage, PlotSeries::LinkQuality, PlotSeries::ControllerTime, PlotSeries::Residual,
    PlotSeries::LoopPeriod};

/// How a series is shown.
struct SeriesInfo
{
    QString name;      ///< in the series list: "Position x"
    QString axisLabel; ///< value axis, with its unit: "x [m]"
    QString key;       ///< object names of its graphs: "x" -> "x.0", "x.0.ref"
    bool perDrone = true;
    bool hasReference = false; ///< a dashed reference graph per drone
    bool logScale = false;
    bool includeZero = false;  ///< magnitudes and durations: the axis starts at 0
    double minSpan = 0.0;      ///< smallest value range shown, so noise is not blown up
    bool shownByDefault = false;
    double nominal = std::numeric_limits<double>::quiet_NaN(); ///< a dashed line at this value, kept in view; NaN: none
};

const SeriesInfo &seriesInfo(PlotSeries series);

/// The plotted value of a per-drone series, in display units (deg, %, m, V); NaN where it is
/// not known now (a pose that is not current, telemetry of a drone that is not connected or has
/// not streamed yet), so the line has a gap rather than a stale flat stretch.
double droneValue(PlotSeries series, const engine::DroneSample &drone, const engine::DroneTelemetry &telemetry);
/// The reference of a series with one (position axes); NaN otherwise.
double referenceValue(PlotSeries series, const engine::DroneSample &drone);
/// A swarm-wide series at one tick, in display units (ms); NaN where there is nothing to show
/// (the residual of a tick that ran no solver, which a log axis cannot draw as 0).
double timingValue(PlotSeries series, const engine::TickTiming &timing);

} // namespace swarm::ui
