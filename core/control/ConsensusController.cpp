#include "control/ConsensusController.h"

#include <QtGlobal>

#include <cmath>

namespace swarm::control {

namespace {

Error argumentError(const char *argument, const QString &expected)
{
    return makeError(QStringLiteral("ConsensusController.") + QLatin1String(argument), expected);
}

/// The drones that reach no drone with a reference input along their follow edges (i follows j
/// when a_ij > 0), as "2, 5".
QString unreferencedDrones(const Eigen::MatrixXd &adjacency, const Eigen::VectorXd &referenceWeights)
{
    const Eigen::Index n = adjacency.rows();
    std::vector<bool> reaches(static_cast<std::size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i)
        reaches[static_cast<std::size_t>(i)] = referenceWeights[i] > 0.0;
    // Fixed point: a drone reaches a reference when one it follows does (at most n rounds).
    for (bool changed = true; changed;) {
        changed = false;
        for (Eigen::Index i = 0; i < n; ++i) {
            if (reaches[static_cast<std::size_t>(i)])
                continue;
            for (Eigen::Index j = 0; j < n; ++j) {
                if (adjacency(i, j) > 0.0 && reaches[static_cast<std::size_t>(j)]) {
                    reaches[static_cast<std::size_t>(i)] = changed = true;
                    break;
                }
            }
        }
    }
    QStringList missing;
    for (Eigen::Index i = 0; i < n; ++i)
        if (!reaches[static_cast<std::size_t>(i)])
            missing << QString::number(i);
    return missing.join(QStringLiteral(", "));
}

} // namespace

Result<std::unique_ptr<ConsensusController>> ConsensusController::create(const Eigen::MatrixXd &adjacency,
                                                                         const Eigen::VectorXd &referenceWeights,
                                                                         const ConsensusSettings &settings,
                                                                         const AccelerationCommand &vehicle)
{
    Q_ASSERT(vehicle.mass > 0.0 && vehicle.gravity > 0.0 && vehicle.maxTilt > 0.0);
    if (Status valid = settings.validate(); !valid)
        return valid.error();
    const Eigen::Index n = adjacency.rows();
    if (n < 1 || adjacency.cols() != n)
        return argumentError("adjacency",
                             QStringLiteral("expected a square matrix of at least one drone, got %1 x %2")
                                 .arg(adjacency.rows())
                                 .arg(adjacency.cols()));
    if (!adjacency.allFinite() || (adjacency.array() < 0.0).any())
        return argumentError("adjacency", QStringLiteral("expected finite weights >= 0"));
    if ((adjacency.diagonal().array() != 0.0).any())
        return argumentError("adjacency", QStringLiteral("expected a zero diagonal (a drone does not follow itself)"));
    if (referenceWeights.size() != n)
        return argumentError(
            "referenceWeights",
            QStringLiteral("expected %1 weights, one per drone, got %2").arg(n).arg(referenceWeights.size()));
    if (!referenceWeights.allFinite() || (referenceWeights.array() < 0.0).any())
        return argumentError("referenceWeights", QStringLiteral("expected finite weights >= 0"));
    if (const QString missing = unreferencedDrones(adjacency, referenceWeights); !missing.isEmpty())
        return argumentError(
            "referenceWeights",
            QStringLiteral("drones %1 follow no drone with a reference input, so their offsets never converge; "
                           "expected every drone to reach the leader or an anchor along the graph")
                .arg(missing));
    return std::unique_ptr<ConsensusController>(
        new ConsensusController(adjacency, referenceWeights, settings, vehicle));
}

ConsensusController::ConsensusController(const Eigen::MatrixXd &adjacency, const Eigen::VectorXd &referenceWeights,
                                         const ConsensusSettings &settings, const AccelerationCommand &vehicle)
    : m_drones(static_cast<int>(adjacency.rows())), m_settings(settings), m_vehicle(vehicle),
      m_offset(static_cast<std::size_t>(m_drones)), m_offsetRate(m_offset.size()), m_next(m_offset.size())
{
    m_rowStart.push_back(0);
    for (int i = 0; i < m_drones; ++i) {
        double total = referenceWeights[i];
        for (int j = 0; j < m_drones; ++j) {
            if (adjacency(i, j) > 0.0) {
                m_neighbour.push_back(j);
                m_weight.push_back(adjacency(i, j));
                total += adjacency(i, j);
            }
        }
        m_rowStart.push_back(static_cast<int>(m_neighbour.size()));
        m_referenceWeight.push_back(referenceWeights[i]);
        // > 0: create() checked that every drone follows someone or has a reference input.
        m_inverseTotal.push_back(1.0 / total);
    }
}

double ConsensusController::discreteStep(double dt) const
{
    return 1.0 - std::exp(-m_settings.discreteRate * dt);
}

Eigen::MatrixXd ConsensusController::stochasticMatrix(double dt) const
{
    const double eps = discreteStep(dt);
    Eigen::MatrixXd l = Eigen::MatrixXd::Zero(m_drones, m_drones + 1);
    for (std::size_t i = 0; i < m_referenceWeight.size(); ++i) {
        const auto row = static_cast<Eigen::Index>(i);
        l(row, row) = 1.0 - eps;
        for (int k = m_rowStart[i]; k < m_rowStart[i + 1]; ++k)
            l(row, m_neighbour[k]) += eps * m_weight[k] * m_inverseTotal[i];
        l(row, m_drones) = eps * m_referenceWeight[i] * m_inverseTotal[i];
    }
    return l;
}

ControllerTick ConsensusController::step(double, double dt, std::span<const ControlledDrone> drones,
                                         std::span<ControlCommand> out)
{
    Q_ASSERT(drones.size() == static_cast<std::size_t>(m_drones) && out.size() == drones.size());
    Q_ASSERT(std::isfinite(dt) && dt > 0.0);
    if (m_settings.form == ConsensusForm::Continuous)
        stepContinuous(drones, out);
    else
        stepDiscrete(dt, drones, out);
    return {};
}

void ConsensusController::stepContinuous(std::span<const ControlledDrone> drones, std::span<ControlCommand> out)
{
    for (std::size_t i = 0; i < drones.size(); ++i) {
        const ControlledDrone &d = drones[i];
        Q_ASSERT(d.position.allFinite() && d.velocity.allFinite() && d.referencePosition.allFinite()
                 && d.referenceVelocity.allFinite());
        m_offset[i] = d.position - d.referencePosition;
        m_offsetRate[i] = d.velocity - d.referenceVelocity;
    }
    for (std::size_t i = 0; i < drones.size(); ++i) {
        // [M e]_i and [M e']_i; the reference node's offset is 0.
        Eigen::Vector3d position = m_referenceWeight[i] * m_offset[i];
        Eigen::Vector3d velocity = m_referenceWeight[i] * m_offsetRate[i];
        for (int k = m_rowStart[i]; k < m_rowStart[i + 1]; ++k) {
            const int j = m_neighbour[k];
            const double w = m_weight[k];
            position += w * (m_offset[i] - m_offset[j]);
            velocity += w * (m_offsetRate[i] - m_offsetRate[j]);
        }
        const Eigen::Vector3d acceleration =
            -m_inverseTotal[i] * (m_settings.positionGain * position + m_settings.velocityGain * velocity);
        out[i] =
            m_vehicle.command(acceleration, yawRateTowards(drones[i].yaw, drones[i].referenceYaw, m_settings.yawGain));
    }
}

void ConsensusController::stepDiscrete(double dt, std::span<const ControlledDrone> drones,
                                       std::span<ControlCommand> out)
{
    if (!m_started) {
        for (std::size_t i = 0; i < drones.size(); ++i)
            m_offset[i] = drones[i].position - drones[i].referencePosition;
        m_started = true;
    }
    // xi(k+1) = L_k xi(k): row i keeps 1 - eps of its own offset and shares eps among the drones
    // it follows and the reference node (offset 0) in proportion to their weights.
    const double eps = discreteStep(dt);
    for (std::size_t i = 0; i < drones.size(); ++i) {
        Eigen::Vector3d followed = Eigen::Vector3d::Zero();
        for (int k = m_rowStart[i]; k < m_rowStart[i + 1]; ++k)
            followed += m_weight[k] * m_offset[m_neighbour[k]];
        m_next[i] = (1.0 - eps) * m_offset[i] + (eps * m_inverseTotal[i]) * followed;
    }
    for (std::size_t i = 0; i < drones.size(); ++i) {
        const ControlledDrone &d = drones[i];
        Q_ASSERT(d.position.allFinite() && d.velocity.allFinite() && d.referencePosition.allFinite()
                 && d.referenceVelocity.allFinite());
        m_offsetRate[i] = (m_next[i] - m_offset[i]) / dt;
        m_offset[i] = m_next[i];
        const Eigen::Vector3d acceleration = m_settings.positionGain * (d.referencePosition + m_offset[i] - d.position)
            + m_settings.velocityGain * (d.referenceVelocity + m_offsetRate[i] - d.velocity);
        out[i] = m_vehicle.command(acceleration, yawRateTowards(d.yaw, d.referenceYaw, m_settings.yawGain));
    }
}

} // namespace swarm::control
