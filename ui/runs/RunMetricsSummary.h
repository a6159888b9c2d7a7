#pragma once

#include "log/FormationMetrics.h"

#include <QString>

#include <optional>

namespace swarm::ui {

/// A run's formation metrics in one line per quantity, as the runs table and the comparison show
/// them. With several formation episodes the worst one counts, as in the comparison report
/// (ui/report/CompareSections.cpp): the largest T_f (none if any episode never formed), mean and
/// max deviation, the smallest time in formation.
struct RunMetricsSummary
{
    int episodes = 0;
    std::optional<double> timeToFormation;   ///< s
    std::optional<double> meanDeviation;     ///< m
    std::optional<double> maxDeviation;      ///< m
    std::optional<double> timeInFormation;   ///< %
    std::optional<double> minDistance;       ///< m
    bool neverFormed = false;                ///< some episode has no T_f

    static RunMetricsSummary of(const log::RunMetrics &metrics);
};

namespace runtext {

/// `value` with `decimals`, or an en dash for none.
QString number(std::optional<double> value, int decimals);
/// "1 min 05 s", for tooltips.
QString duration(double seconds);

} // namespace runtext

} // namespace swarm::ui
