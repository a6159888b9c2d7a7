#include "study/StudyFaults.h"

namespace swarm::study {

void StudyFaults::add(mission::Mission &m)
{
    // The planned flight: every phase but the landing at its duration (waiting phases end
    // sooner when the swarm gets there first, so the faults come no later than planned).
    double flight = 0.0;
    for (const mission::Phase &p : m.phases) {
        if (p.kind != mission::Phase::Kind::Land)
            flight += p.duration;
    }
    const int last = static_cast<int>(m.drones.size()) - 1;
    mission::FaultEntry mocap;
    mocap.kind = mission::FaultEntry::Kind::MocapLoss;
    mocap.target = last;
    mocap.start = kBeforeTakeOff + 0.40 * flight;
    mocap.end = mocap.start + kMocapLoss;
    mission::FaultEntry radio;
    radio.kind = mission::FaultEntry::Kind::RadioBlackout;
    radio.target = m.drones.back().uri.dongleIndex;
    radio.start = kBeforeTakeOff + 0.65 * flight;
    radio.end = radio.start + kRadioBlackout;
    m.faults.push_back(mocap);
    m.faults.push_back(radio);
}

} // namespace swarm::study
