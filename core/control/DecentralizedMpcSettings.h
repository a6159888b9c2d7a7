#pragma once

#include "util/Result.h"

#include <cstdint>

namespace swarm::control {

/// Parameters of the decentralized MPC (controller.decentralized in docs/missions.md; thesis
/// §4.2 "local perception", figure 7b): one C/GMRES problem per drone, with the collision terms
/// of the neighbours it senses, on the trajectories they predicted and shared.
struct DecentralizedMpcSettings
{
    /// [ticks] upper bound of shareDelay: 1 s at 100 Hz, as long as the horizon the shares cover.
    static constexpr int kMaxShareDelay = 100;
    static constexpr int kMaxWorkers = 256; ///< upper bound of workers

    /// [m] a drone's collision terms use only the drones measured closer than this (local
    /// perception). 1e4 is effectively unlimited.
    double sensingRadius = 2.0;
    /// Of the drones within the sensing radius, only the nearest this many are neighbours (a
    /// perception that tracks a bounded number of others; ties by drone order); 0: all of them.
    int maxNeighbours = 0;
    /// [ticks] age of the predicted trajectories a drone uses beyond the one tick every share has
    /// (the problems of one tick are solved independently, so the freshest shares are those of the
    /// previous tick); 0: the previous tick's.
    int shareDelay = 0;
    /// Probability in [0, 1] that one share (one drone's predicted trajectory to one neighbour)
    /// is lost; a lost share is extrapolated from the last one received (1: no shares at all,
    /// every drone sees its neighbours only as measured).
    double shareLoss = 0.0;
    std::uint64_t shareLossSeed = 1; ///< seed of the share-loss draws (same seed, same bits)
    /// Worker threads solving the drones' problems within a tick; 0: one per core of the machine.
    /// The results do not depend on it.
    int workers = 0;

    /// Checks every field; the Error names it ("DecentralizedMpcSettings.<field>").
    Status validate() const;
};

} // namespace swarm::control
