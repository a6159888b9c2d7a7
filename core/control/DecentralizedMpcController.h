#pragma once

#include "control/CgmresSettings.h"
#include "control/CgmresSolver.h"
#include "control/DecentralizedMpcSettings.h"
#include "control/DroneFormationProblem.h"
#include "control/FormationController.h"
#include "control/FormationProblemSettings.h"
#include "control/TrajectoryShareStore.h"
#include "control/WorkerPool.h"
#include "util/Result.h"

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace swarm::control {

/**
 * The decentralized formation MPC (docs/controller.md, "Decentralized MPC"; thesis §4.2 figure 7b,
 * local perception): one DroneFormationProblem and one CgmresSolver per drone, each on that
 * drone's measured state and its taxonomy reference. A drone's collision terms cover the drones it
 * senses (measured closer than sensingRadius) along the predicted trajectories they shared
 * (TrajectoryShareStore: one tick old, plus shareDelay, lost shares extrapolated; a neighbour
 * without a usable share is modelled by its measured position and velocity).
 *
 * Each tick, drone i's whole work (sense, receive, solve, publish its own prediction) reads only
 * the tick's measured states and shares of earlier ticks, so the drones run in parallel on a
 * WorkerPool (settings.workers) and the results are the same bits for every pool size. A drone
 * whose solver rejects its step gets valid = false (the engine flies it on its PID fallback),
 * shares a constant-velocity prediction from its measured state, and is re-initialised from the
 * measured state on the next tick. step() allocates nothing.
 */
class DecentralizedMpcController final : public FormationController, private PoolJob
{
public:
    /// Validates every setting (the error names the field) and sizes every buffer.
    static Result<std::unique_ptr<DecentralizedMpcController>> create(int drones,
        const FormationProblemSettings &problem, const CgmresSettings &solver,
        const DecentralizedMpcSettings &settings);
    ~DecentralizedMpcController() override;

    int droneCount() const override { return static_cast<int>(m_drones.size()); }
    ControllerTick step(double t, double dt, std::span<const ControlledDrone> drones,
                        std::span<ControlCommand> out) override;
    void reset() override;

    int poolSize() const { return m_pool.size(); }
    /// Of the last step, per drone: its wall time [us] (sense, receive, solve, publish), its
    /// solver's report, and how many neighbours its collision terms covered.
    double droneMicroseconds(int drone) const { return m_drones.at(static_cast<std::size_t>(drone))->micros; }
    const CgmresReport &droneReport(int drone) const { return m_drones.at(static_cast<std::size_t>(drone))->report; }
    int droneNeighbours(int drone) const { return m_drones.at(static_cast<std::size_t>(drone))->problem.neighbourCount(); }

private:
    struct Drone
    {
        Drone(DroneFormationProblem p) : problem(std::move(p)) {}
        DroneFormationProblem problem;
        std::unique_ptr<CgmresSolver> solver; ///< references problem: Drone never moves
        Eigen::VectorXd state = Eigen::VectorXd::Zero(DroneFormationProblem::kStates);
        Eigen::VectorXd hover = Eigen::VectorXd::Zero(DroneFormationProblem::kInputs);
        bool initialised = false;
        CgmresReport report;
        ControlCommand command;
        /// Candidates of this tick: (squared distance, drone) of the drones within the sensing
        /// radius; capacity n - 1.
        std::vector<std::pair<double, int>> sensed;
        int delivered = 0;
        int lost = 0;
        double micros = 0.0;
    };

    DecentralizedMpcController(int drones, const FormationProblemSettings &problem,
                               const DecentralizedMpcSettings &settings, TrajectoryShareStore shares);

    void run(int drone) override; // PoolJob: drone's whole tick
    void solve(int drone);
    void publish(const Drone &d, double t, PredictedTrajectory &share) const;

    DecentralizedMpcSettings m_settings;
    double m_sensing2;  ///< sensingRadius^2
    double m_culling2;  ///< neighbourRadius()^2, or +inf without culling
    int m_horizonSteps = 0;
    std::vector<std::unique_ptr<Drone>> m_drones;
    std::vector<PredictedTrajectory> m_perceived; ///< per drone: its measured state, constant velocity
    TrajectoryShareStore m_shares;
    WorkerPool m_pool;
    std::int64_t m_nextTick = 0;
    // The tick being stepped, for run().
    std::int64_t m_tick = 0;
    double m_time = 0.0;
    std::span<const ControlledDrone> m_inputs;
};

} // namespace swarm::control
