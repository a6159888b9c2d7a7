#pragma once

namespace swarm::mission {

/// A fault the mission schedules in the simulated world (docs/missions.md, "faults[i]"): what the
/// operator asks to be drilled. core/session turns it into a sim::Fault (WorldSetup.h).
struct FaultEntry
{
    enum class Kind {
        MocapLoss,     ///< the mocap system loses drone's body from start to end
        RadioBlackout, ///< every attempt through dongle (-1: all) is lost from start to end
        MotorFailure,  ///< drone's motor keeps only 'value' of its thrust from start on
        BatteryDrop,   ///< drone's battery loses the fraction 'value' of its charge at start
        TipOver,       ///< drone lies on its side on the floor from start until end (knocked over, picked up)
        Displaced,     ///< at start, drone is put down 'value' m along +x from where it stands (misplaced by hand)
    };
    static constexpr double kMaxDisplacement = 10.0; ///< m, Displaced

    /// Faults that last from start to end; the others happen at start and stay.
    bool hasEnd() const { return kind == Kind::MocapLoss || kind == Kind::RadioBlackout || kind == Kind::TipOver; }
    Kind kind = Kind::MocapLoss;
    double start = 0.0; ///< s
    double end = 0.0;   ///< s; only for the faults that hasEnd()
    int target = -1;    ///< drone index, or dongle index for RadioBlackout
    int motor = 0;      ///< MotorFailure: 0..3 for M1..M4
    double value = 0.0; ///< MotorFailure: remaining thrust share; BatteryDrop: charge fraction lost; Displaced: m
};

} // namespace swarm::mission
