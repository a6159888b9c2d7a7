#pragma once

#include <QJsonObject>
#include <QString>

namespace swarm::bench {

/// What `swarmstation-bench mpc` runs.
struct MpcBenchmarkOptions
{
    int drones = 4;
    int horizonSteps = 20;          ///< N
    int kmax = 5;                   ///< GMRES iterations per update (C/GMRES only)
    int updates = 1000;             ///< control ticks at 100 Hz
    QString solver = QStringLiteral("cgmres"); ///< "cgmres" or "ipopt"
    bool speedReference = false;    ///< thesis §6.9 variant: the ramp's velocity is tracked too
    /// mission::ControllerKind name of the controller flown: centralized_mpc (runMpcBenchmark) or
    /// decentralized_mpc (runDecentralizedMpcBenchmark); main.cpp dispatches on it.
    QString controller = QStringLiteral("centralized_mpc");
};

/**
 * Closed loop of the formation OCP (control::FormationProblem) on its own model: drones start at
 * rest on a line 0.6 m apart at z = 0.5 and fly to a 1 m grid at z = 1 (docs/controller.md,
 * 4. Measured) along slot references ramping at 0.5 m/s, 100 Hz, the plant integrated exactly
 * (zero-order hold). Each tick times the neighbour-list
 * rebuild plus the solver call: C/GMRES update(), or Ipopt solving the same discretised OCP
 * (same N and horizon schedule T(t)) from the previous solution. Returns median_us, p99_us,
 * mean_residual, rejected, closed_loop_cost (sum over ticks of dt_s L(t, x, u) with the problem's
 * own stage cost), and the formation figures.
 */
QJsonObject runMpcBenchmark(const MpcBenchmarkOptions &options, QString *error);

} // namespace swarm::bench
