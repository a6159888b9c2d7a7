#pragma once

#include "control/FormationProblemSettings.h"
#include "control/OptimalControlProblem.h"
#include "util/Result.h"

#include <Eigen/Core>

#include <vector>

namespace swarm::control {

/**
 * The centralized formation OCP of thesis §4.4, in the z-up world frame (docs/architecture.md,
 * Frames and units; the thesis writes z down, so its hover thrust +m g along z-down becomes +m g along +z here).
 *
 * Per drone i (7 states, 4 inputs, stacked drone after drone):
 *     x_i = [p (3), v (3), psi],  u_i = [a_x, a_y, a_z, r]   (a = f / m, specific force [m/s^2])
 *     p' = v,   v' = a - g e_z,   psi' = r                    (linear model around hover, §4.4)
 * Hover working point: a = g e_z (f_z = m g), r = 0. The cost (thesis §4.4 "Cost Function"):
 *     L   = sum_i  Q_p |p_i - p_ref,i(tau)|^2 + Q_v |v_i - v_ref,i|^2 + Q_psi (psi_i - psi_ref,i)^2
 *                + R_a |a_i - g e_z|^2 + R_r r_i^2
 *                + gamma_u max(0, a_x,i^2 + a_y,i^2 - (g alpha_max)^2)^2
 *         + gamma_r sum_{i<j} max(0, R_r^2 - |p_i - p_j|^2)^2
 *     phi = sum_i  S_p |p_i - p_ref,i(t+T)|^2 + S_v |v_i - v_ref,i|^2 + S_psi (psi_i - psi_ref,i)^2.
 * Without speed reference (§6.8) v_ref = 0 and p_ref is constant; with it (§6.9) v_ref is the
 * given velocity and p_ref(tau) = p_ref + v_ref (tau - t0). The input scaling (specific force
 * instead of newtons) and the weights' units are in FormationProblemSettings.
 *
 * Pairs. The pair sums run over a neighbour list that updateNeighbours() rebuilds once per tick
 * from the measured state (FormationProblemSettings::neighbourRadius()); before the first call
 * every pair is in the list. Gradients are by hand (DerivativeChecker in tst_formationproblem).
 *
 * No function allocates after create(). Not thread-safe; setReference() and updateNeighbours()
 * must not run while the solver evaluates the problem.
 */
class FormationProblem final : public OptimalControlProblem
{
public:
    static constexpr int kStatesPerDrone = 7;
    static constexpr int kInputsPerDrone = 4;

    /// Validates the settings (the error names the field) and sizes every buffer. References
    /// start at the origin with zero velocity and yaw.
    static Result<FormationProblem> create(int drones, const FormationProblemSettings &settings);

    int droneCount() const { return m_drones; }
    const FormationProblemSettings &settings() const { return m_settings; }

    /// Reference of one drone at time t0 (position m, velocity m/s, yaw rad); over the horizon
    /// the position is extrapolated along the velocity when speedReference is on. Without it the
    /// velocity is ignored (the drone is driven to rest at the position).
    void setReference(int drone, const Eigen::Vector3d &position, const Eigen::Vector3d &velocity,
                      double yaw, double t0);
    /// Reference position at time t (after extrapolation) and the velocity reference in force.
    Eigen::Vector3d referencePosition(int drone, double t) const;
    Eigen::Vector3d referenceVelocity(int drone) const;

    /// Rebuilds the culled pair list from the current state (call once per control tick, before
    /// the solver update; allocation-free after create()). It also unwraps each yaw reference to
    /// within pi of the measured yaw, so the yaw error stays smooth (no wrap in the hot path).
    void updateNeighbours(const ConstVectorRef &x);
    /// Pairs in the current list, and n (n - 1) / 2.
    int neighbourPairCount() const { return static_cast<int>(m_pairs.size()); }
    int totalPairCount() const { return m_drones * (m_drones - 1) / 2; }

    /// Packs measured position, velocity, yaw of drone i into x.
    static void packState(int drone, const Eigen::Vector3d &p, const Eigen::Vector3d &v, double yaw,
                          VectorRef x);
    /// The world force [N] (gravity compensation included, i.e. what the thrust vector must be)
    /// and yaw rate [rad/s] that u asks of drone i.
    Eigen::Vector3d force(const ConstVectorRef &u, int drone) const;
    double yawRate(const ConstVectorRef &u, int drone) const;
    /// u for every drone hovering (initial guess).
    Eigen::VectorXd hoverInput() const;

    // OptimalControlProblem
    Eigen::Index nx() const override { return Eigen::Index(kStatesPerDrone) * m_drones; }
    Eigen::Index nu() const override { return Eigen::Index(kInputsPerDrone) * m_drones; }
    void dynamics(double t, const ConstVectorRef &x, const ConstVectorRef &u,
                  VectorRef dx) const override;
    double stageCost(double t, const ConstVectorRef &x, const ConstVectorRef &u) const override;
    double terminalCost(double t, const ConstVectorRef &x) const override;
    void terminalGradient(double t, const ConstVectorRef &x, VectorRef phix) const override;
    void hamiltonianGradientX(double t, const ConstVectorRef &x, const ConstVectorRef &u,
                              const ConstVectorRef &lambda, VectorRef hx) const override;
    void hamiltonianGradientU(double t, const ConstVectorRef &x, const ConstVectorRef &u,
                              const ConstVectorRef &lambda, VectorRef hu) const override;
    void hamiltonianGradients(double t, const ConstVectorRef &x, const ConstVectorRef &u,
                              const ConstVectorRef &lambda, VectorRef hx,
                              VectorRef hu) const override;

private:
    FormationProblem(int drones, const FormationProblemSettings &settings);

    /// Per drone: [p_ref(3) at t0, v_ref(3), psi_ref (unwrapped), t0].
    static constexpr int kReferenceStride = 8;

    void trackingGradientX(double t, const double *x, const double *lambda, double *hx) const;
    void inputGradientU(const double *u, const double *lambda, double *hu) const;
    void addCollisionGradient(const double *x, double *hx) const;
    /// Reference state of drone i at time t into ref[0..6].
    void referenceState(int drone, double t, double *ref) const;

    int m_drones;
    FormationProblemSettings m_settings;
    double m_tiltBound2;  ///< (g alpha_max)^2
    double m_radius2;     ///< R_r^2
    Eigen::VectorXd m_reference;
    Eigen::VectorXd m_yawReference; ///< as given, before unwrapping
    /// State offsets (7 i, 7 j) of the pairs in the current neighbour list; capacity n (n - 1) / 2
    /// is reserved in create(), so rebuilding never allocates.
    struct Pair { Eigen::Index a; Eigen::Index b; };
    std::vector<Pair> m_pairs;
};

} // namespace swarm::control
