#pragma once

// Factory for the data-driven tests: problems by name, with a sensible state and input guess.

#include "LinearQuadraticProblem.h"
#include "ToyProblems.h"
#include "ToySwarmProblem.h"

#include <QString>

#include <memory>

namespace swarm::control::test {

struct ProblemCase
{
    std::unique_ptr<OptimalControlProblem> problem;
    Eigen::VectorXd x0;
    Eigen::VectorXd inputGuess;
};

inline ProblemCase makeProblemCase(const QString &name)
{
    ProblemCase c;
    if (name == QLatin1String("pendulum")) {
        c.problem = std::make_unique<PendulumProblem>();
        c.x0 = Eigen::Vector2d(0.3, -0.2);
    } else if (name == QLatin1String("unicycle")) {
        c.problem = std::make_unique<UnicycleProblem>();
        c.x0 = Eigen::Vector3d(-0.5, 0.4, 0.1);
    } else if (name == QLatin1String("doubleIntegrator")) {
        c.problem = std::make_unique<LinearQuadraticProblem>(LinearQuadraticProblem::doubleIntegrator());
        c.x0 = (Eigen::VectorXd(4) << 1.0, -0.5, -0.8, 0.3).finished();
    } else if (name.startsWith(QLatin1String("swarm"))) {
        auto swarm = std::make_unique<ToySwarmProblem>(name.mid(5).toInt());
        swarm->setLineToGrid();
        c.x0 = swarm->lineStart();
        c.inputGuess = swarm->hoverInput();
        c.problem = std::move(swarm);
    }
    Q_ASSERT(c.problem);
    if (c.inputGuess.size() == 0)
        c.inputGuess = Eigen::VectorXd::Zero(c.problem->nu());
    return c;
}

} // namespace swarm::control::test
