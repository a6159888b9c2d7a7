#pragma once

#include "log/StudyStore.h"
#include "mission/Mission.h"
#include "util/Result.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace swarm::study {

/// What `swarmstation-cli study` was asked, as typed (docs/study.md): lists are comma-separated
/// and each list option may be given more than once.
struct StudyRequest
{
    QStringList missions;    ///< --missions: mission files
    QStringList controllers; ///< --controllers: controller kinds (docs/missions.md, controller.kind)
    QStringList drones;      ///< --drones: drone counts
    QString seeds;           ///< --seeds: N, the seeds 1..N
    bool faults = false;     ///< --faults: every cell also with the study's faults (StudyFaults)
};

/// One cell of the plan: the mission made for it, or why it is skipped.
struct PlannedCell
{
    log::StudyCell cell;
    QString missionFile;
    std::optional<mission::Mission> mission; ///< as flown: resized, controller, seed, faults
    QString skipped;                         ///< why there is no mission
};

/// The cells of a study: every mission x controller x drone count x seed (x with and without
/// faults), in that order. Parsing and validation name the option and the value at fault
/// ("--drones: expected whole numbers in [1, 64] separated by commas, got \"4,x\"").
class StudyPlan
{
public:
    static constexpr int kMaxSeeds = 1000;

    static Result<StudyPlan> fromRequest(const StudyRequest &request);

    const std::vector<PlannedCell> &cells() const { return m_cells; }
    std::size_t runnableCount() const;

private:
    std::vector<PlannedCell> m_cells;
};

} // namespace swarm::study
