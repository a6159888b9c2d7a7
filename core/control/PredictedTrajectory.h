#pragma once

#include <Eigen/Core>

namespace swarm::control {

/**
 * One drone's predicted positions as another drone's decentralized MPC uses them (docs/controller.md,
 * "Decentralized MPC"): points p_0 ... p_{n-1} at stamp + k step, and beyond the last point the
 * straight line along its velocity. One point (or step 0) is a constant-velocity prediction, what a
 * drone knows of a neighbour it senses but has no share from. position(t) interpolates linearly on
 * the grid, so a share made at an earlier tick is read at the receiver's own times: its age shifts
 * it, nothing else. Sized once (capacity points); nothing allocates afterwards.
 */
class PredictedTrajectory
{
public:
    explicit PredictedTrajectory(int capacity = 1) : m_positions(3, capacity < 1 ? 1 : capacity) {}

    int capacity() const { return static_cast<int>(m_positions.cols()); }
    int points() const { return m_points; }
    double stamp() const { return m_stamp; }
    double step() const { return m_step; }
    const Eigen::Vector3d &endVelocity() const { return m_endVelocity; }

    /// p(t) = position at t0, moving at velocity.
    void setConstantVelocity(double t0, const Eigen::Vector3d &position, const Eigen::Vector3d &velocity)
    {
        m_stamp = t0;
        m_step = 0.0;
        m_inverseStep = 0.0;
        m_points = 1;
        m_positions.col(0) = position;
        m_endVelocity = velocity;
    }

    /// Starts a grid of points at stamp, `step` apart; fill with setPoint(), then setEndVelocity().
    void beginGrid(double stamp, double step, int points)
    {
        m_stamp = stamp;
        m_step = step > 0.0 ? step : 0.0;
        m_inverseStep = m_step > 0.0 ? 1.0 / m_step : 0.0;
        m_points = (points < 1 ? 1 : (points > capacity() ? capacity() : points));
        if (m_step == 0.0)
            m_points = 1; // a zero-length horizon predicts nothing beyond its start
    }
    void setPoint(int k, const double *position)
    {
        if (k < m_points)
            m_positions.col(k) = Eigen::Vector3d(position[0], position[1], position[2]);
    }
    void setEndVelocity(const double *velocity) { m_endVelocity = Eigen::Vector3d(velocity[0], velocity[1], velocity[2]); }

    /// The predicted position at time t into out[0..2] (hot path: no Eigen temporaries). Before
    /// the stamp: the first point (a share is never read before it was made).
    void position(double t, double *out) const
    {
        const double *p = m_positions.data();
        // A multiplication: this runs per neighbour and grid point of every residual evaluation.
        const double s = (t - m_stamp) * m_inverseStep;
        const int last = m_points - 1;
        if (s >= static_cast<double>(last)) {
            const double beyond = t - (m_stamp + m_step * last);
            const double *q = p + 3 * last;
            for (int k = 0; k < 3; ++k)
                out[k] = q[k] + m_endVelocity(k) * beyond;
            return;
        }
        if (!(s > 0.0)) {
            out[0] = p[0];
            out[1] = p[1];
            out[2] = p[2];
            return;
        }
        const int i = static_cast<int>(s);
        const double f = s - i;
        const double *a = p + 3 * i, *b = a + 3;
        for (int k = 0; k < 3; ++k)
            out[k] = a[k] + f * (b[k] - a[k]);
    }
    Eigen::Vector3d position(double t) const
    {
        Eigen::Vector3d out;
        position(t, out.data());
        return out;
    }

private:
    Eigen::Matrix3Xd m_positions;
    Eigen::Vector3d m_endVelocity = Eigen::Vector3d::Zero();
    double m_stamp = 0.0;
    double m_step = 0.0;
    double m_inverseStep = 0.0; ///< 1 / step, 0 for a single point
    int m_points = 1;
};

} // namespace swarm::control
