#include "control/ConsensusSettings.h"

#include <cmath>

namespace swarm::control {

QString consensusFormName(ConsensusForm form)
{
    return form == ConsensusForm::Discrete ? QStringLiteral("discrete") : QStringLiteral("continuous");
}

std::optional<ConsensusForm> consensusFormFromName(const QString &name)
{
    if (name == QLatin1String("continuous"))
        return ConsensusForm::Continuous;
    if (name == QLatin1String("discrete"))
        return ConsensusForm::Discrete;
    return std::nullopt;
}

QStringList consensusFormNames()
{
    return {QStringLiteral("continuous"), QStringLiteral("discrete")};
}

Status ConsensusSettings::validate() const
{
    // Local helpers: file-scope ones would clash with the other settings files in a unity build.
    const auto fieldError = [](const char *field, const char *expected) {
        return makeError(QStringLiteral("ConsensusSettings.") + QLatin1String(field), QLatin1String(expected));
    };
    const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
    if (form != ConsensusForm::Continuous && form != ConsensusForm::Discrete)
        return fieldError("form", "expected continuous or discrete");
    if (!positive(positionGain))
        return fieldError("positionGain", "expected a finite gain > 0 in 1/s^2");
    if (!positive(velocityGain))
        return fieldError("velocityGain", "expected a finite gain > 0 in 1/s");
    if (!positive(referenceWeight))
        return fieldError("referenceWeight", "expected a finite weight > 0");
    if (!positive(discreteRate))
        return fieldError("discreteRate", "expected a finite rate > 0 in 1/s");
    if (!(std::isfinite(yawGain) && yawGain >= 0.0))
        return fieldError("yawGain", "expected a finite gain >= 0 in 1/s");
    return Done{};
}

} // namespace swarm::control
