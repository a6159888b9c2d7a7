#pragma once

#include "control/DecentralizedMpcSettings.h"
#include "control/PredictedTrajectory.h"
#include "util/Result.h"

#include <cstdint>
#include <vector>

namespace swarm::control {

/**
 * The predicted trajectories the drones of the decentralized MPC share (docs/controller.md,
 * "Decentralized MPC", the share model). Every tick k each drone publishes its predicted positions
 * over the horizon (outbox); at tick k a receiver gets, from each neighbour it senses, the share
 * that neighbour published at tick k - 1 - shareDelay (one tick old at least: the problems of one
 * tick are solved independently). A delivery is lost with probability shareLoss, drawn from a hash
 * of (shareLossSeed, k, sender, receiver), so a draw never depends on which thread asks or in which
 * order. A receiver whose delivery was lost keeps using the last share it received from that
 * sender, read at its own times (the age shifts it; past its end it continues along its end
 * velocity), for at most kExtrapolatedTicks ticks beyond the normal age; after that, or before any
 * share arrived, receive() returns nothing and the receiver models the neighbour by its measured
 * state (local perception alone).
 *
 * Threads: during one tick k, receive(r, ., k) for distinct receivers r and outbox(s, k) for
 * distinct senders s may run concurrently (each writes only its own row or slot; a receiver reads
 * slots of ticks <= k - 1, which no sender writes at tick k). Nothing allocates after create().
 */
class TrajectoryShareStore
{
public:
    /// Ticks a lost share is extrapolated before the neighbour counts as unshared: 0.5 s at 100 Hz,
    /// half of the default horizon the share covers.
    static constexpr int kExtrapolatedTicks = 50;

    /// `points` per share (N + 1 for a horizon of N steps). The settings must be valid.
    static Result<TrajectoryShareStore> create(int drones, int points, const DecentralizedMpcSettings &settings);

    int droneCount() const { return m_drones; }

    /// Forgets every share: shares published before `tick` are never delivered.
    void reset(std::int64_t tick);

    /// Where sender publishes its share of tick `tick` (fill it during that tick).
    PredictedTrajectory &outbox(int sender, std::int64_t tick);

    struct Delivery
    {
        const PredictedTrajectory *share = nullptr; ///< nullptr: no usable share, use the measured state
        bool delivered = false;                     ///< a share arrived this tick
        bool lost = false;                          ///< a share was due this tick and was lost
    };
    /// What `receiver` has of `sender` at tick `tick` (call at most once per pair and tick).
    Delivery receive(int receiver, int sender, std::int64_t tick);

    /// The loss draw of one delivery: uniform in [0, 1) from (seed, tick, sender, receiver).
    static double lossDraw(std::uint64_t seed, std::int64_t tick, int sender, int receiver);

private:
    TrajectoryShareStore(int drones, int points, const DecentralizedMpcSettings &settings);

    std::size_t slot(int sender, std::int64_t tick) const;

    int m_drones;
    int m_delay;
    double m_loss;
    std::uint64_t m_seed;
    int m_depth; ///< ring slots per sender: delay + 2 + kExtrapolatedTicks
    std::int64_t m_firstTick = 0;
    std::vector<PredictedTrajectory> m_ring;    ///< sender-major, m_depth per sender
    std::vector<std::int64_t> m_ringTick;       ///< tick each ring slot was published at, -1 none
    std::vector<std::int64_t> m_lastReceived;   ///< receiver-major n x n, -1 none
};

} // namespace swarm::control
