#include "report/RunSections.h"

namespace swarm::report {

std::vector<ReportSection> runSections(const RunData &run)
{
    std::vector<ReportSection> sections;
    sections.push_back(summarySection(run));
    sections.push_back(radioDelaySection(run));
    sections.push_back(mocapSection(run));
    sections.push_back(yawSection(run));
    sections.push_back(positionSection(run));
    sections.push_back(trajectorySection(run));
    sections.push_back(deviationSection(run));
    sections.push_back(speedReferenceSection(run));
    sections.push_back(timingSection(run));
    sections.push_back(operationsSection(run));
    return sections;
}

QString droneName(const RunData &run, int index, int *colour)
{
    for (std::size_t i = 0; i < run.drones.size(); ++i) {
        if (run.drones[i].info.index == index) {
            if (colour)
                *colour = static_cast<int>(i);
            return run.drones[i].info.name;
        }
    }
    if (colour)
        *colour = index;
    return QStringLiteral("drone %1").arg(index);
}

std::optional<bool> timeToFormationPass(std::optional<double> timeToFormation)
{
    if (!timeToFormation)
        return false; // never reached the formation: the criterion is failed, not unknown
    return *timeToFormation <= kMaxTimeToFormation;
}

std::optional<bool> meanDeviationPass(double meanDeviation) { return meanDeviation < kMaxMeanDeviation; }

std::optional<bool> minDistancePass(const RunData &run)
{
    if (!run.metrics || !run.metrics->minInterDroneDistance || !run.parameters.collisionRadius)
        return std::nullopt;
    return *run.metrics->minInterDroneDistance >= kMinDistanceFactor * run.parameters.collisionRadius->value;
}

} // namespace swarm::report
