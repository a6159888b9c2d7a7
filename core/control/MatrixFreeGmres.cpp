#include "control/MatrixFreeGmres.h"

namespace swarm::control {

MatrixFreeGmres::MatrixFreeGmres(Eigen::Index maxDimension, int maxIterations)
    : m_maxIterations(maxIterations),
      m_basis(Eigen::MatrixXd::Zero(maxDimension, maxIterations + 1)),
      m_hessenberg(Eigen::MatrixXd::Zero(maxIterations + 1, maxIterations)),
      m_cos(Eigen::VectorXd::Zero(maxIterations)),
      m_sin(Eigen::VectorXd::Zero(maxIterations)),
      m_rhs(Eigen::VectorXd::Zero(maxIterations + 1)),
      m_y(Eigen::VectorXd::Zero(maxIterations))
{
    assert(maxDimension > 0 && maxIterations > 0);
}

} // namespace swarm::control
