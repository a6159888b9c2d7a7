#pragma once

#include "control/FormationProblemSettings.h"
#include "control/OptimalControlProblem.h"
#include "control/PredictedTrajectory.h"
#include "util/Result.h"

#include <Eigen/Core>

#include <vector>

namespace swarm::control {

/**
 * One drone's OCP of the decentralized MPC (docs/controller.md, "Decentralized MPC"; thesis §4.2
 * figure 7b, §4.4): the centralized FormationProblem's cost and model for drone i alone, with the
 * neighbours' positions not unknowns but the trajectories they shared, p_j(tau):
 *
 *     x = [p (3), v (3), psi],  u = [a_x, a_y, a_z, r],   p' = v,  v' = a - g e_z,  psi' = r
 *     L   = Q_p |p - p_ref(tau)|^2 + Q_v |v - v_ref|^2 + Q_psi (psi - psi_ref)^2
 *         + R_a |a - g e_z|^2 + R_r r^2 + gamma_u max(0, a_x^2 + a_y^2 - (g alpha_max)^2)^2
 *         + gamma_r sum_{j sensed} max(0, R_r^2 - |p - p_j(tau)|^2)^2
 *     phi = S_p |p - p_ref(t+T)|^2 + S_v |v - v_ref|^2 + S_psi (psi - psi_ref)^2
 *
 * Each collision term is the centralized pair term seen from one side: its gradient in p is the
 * centralized problem's gradient in p_i; the coupling through p_j (the other drone moving away)
 * is what each drone's own problem supplies. p_j(tau) depends on time, so the problem is
 * time-varying and the solver's F_t carries the neighbours' motion. Settings and units are
 * FormationProblemSettings'; its pair culling applies to the sensed neighbours.
 *
 * The neighbours are referenced, not owned: they must stay valid and unchanged while the solver
 * evaluates the problem. Nothing allocates after create(). Not thread-safe; one problem per drone.
 */
class DroneFormationProblem final : public OptimalControlProblem
{
public:
    static constexpr int kStates = 7;
    static constexpr int kInputs = 4;

    /// Validates the settings (the error names the field); room for `maxNeighbours` neighbours.
    static Result<DroneFormationProblem> create(int maxNeighbours, const FormationProblemSettings &settings);

    const FormationProblemSettings &settings() const { return m_settings; }

    /// Reference at t0 (position m, velocity m/s, yaw rad), as FormationProblem::setReference;
    /// the yaw is moved by whole turns to within pi of measuredYaw, so psi - psi_ref needs no wrap.
    void setReference(const Eigen::Vector3d &position, const Eigen::Vector3d &velocity, double yaw, double t0,
                      double measuredYaw);

    /// The collision terms run over these neighbours' predicted positions until the next call.
    void clearNeighbours() { m_count = 0; }
    /// Adds one (asserted: at most maxNeighbours).
    void addNeighbour(const PredictedTrajectory &neighbour);
    int neighbourCount() const { return m_count; }
    int maxNeighbours() const { return static_cast<int>(m_neighbours.size()); }

    /// Packs the measured state into x (7 values).
    static void packState(const Eigen::Vector3d &p, const Eigen::Vector3d &v, double yaw, VectorRef x);
    /// u for hovering (initial guess).
    Eigen::Vector4d hoverInput() const { return {0.0, 0.0, m_settings.gravity, 0.0}; }
    /// World force [N], gravity compensation included, and yaw rate [rad/s] that u asks for.
    Eigen::Vector3d force(const ConstVectorRef &u) const { return m_settings.mass * u.head<3>(); }

    // OptimalControlProblem
    Eigen::Index nx() const override { return kStates; }
    Eigen::Index nu() const override { return kInputs; }
    void dynamics(double t, const ConstVectorRef &x, const ConstVectorRef &u, VectorRef dx) const override;
    double stageCost(double t, const ConstVectorRef &x, const ConstVectorRef &u) const override;
    double terminalCost(double t, const ConstVectorRef &x) const override;
    void terminalGradient(double t, const ConstVectorRef &x, VectorRef phix) const override;
    void hamiltonianGradientX(double t, const ConstVectorRef &x, const ConstVectorRef &u,
                              const ConstVectorRef &lambda, VectorRef hx) const override;
    void hamiltonianGradientU(double t, const ConstVectorRef &x, const ConstVectorRef &u,
                              const ConstVectorRef &lambda, VectorRef hu) const override;
    void hamiltonianGradients(double t, const ConstVectorRef &x, const ConstVectorRef &u,
                              const ConstVectorRef &lambda, VectorRef hx, VectorRef hu) const override;

private:
    DroneFormationProblem(int maxNeighbours, const FormationProblemSettings &settings);

    void referenceState(double t, double *ref) const;
    void stateGradient(double t, const double *x, const double *lambda, double *hx) const;
    void inputGradient(const double *u, const double *lambda, double *hu) const;

    FormationProblemSettings m_settings;
    double m_tiltBound2; ///< (g alpha_max)^2
    double m_radius2;    ///< R_r^2
    double m_reference[8] = {}; ///< p_ref (3) at t0, v_ref (3), psi_ref (unwrapped), t0
    std::vector<const PredictedTrajectory *> m_neighbours; ///< capacity slots, the first m_count used
    int m_count = 0;
};

} // namespace swarm::control
