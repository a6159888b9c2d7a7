#include "control/PotentialFieldSettings.h"

#include <cmath>

namespace swarm::control {

Status PotentialFieldSettings::validate() const
{
    // Local helpers: file-scope ones would clash with the other settings files in a unity build.
    const auto fieldError = [](const char *field, const char *expected) {
        return makeError(QStringLiteral("PotentialFieldSettings.") + QLatin1String(field), QLatin1String(expected));
    };
    const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
    const auto nonNegative = [](double v) { return std::isfinite(v) && v >= 0.0; };
    if (!nonNegative(deadZone))
        return fieldError("deadZone", "expected a finite distance >= 0 in m (d1)");
    if (!(std::isfinite(linearZone) && linearZone > deadZone))
        return fieldError("linearZone", "expected a finite distance in m above deadZone (d2 > d1)");
    if (!positive(attractionGain))
        return fieldError("attractionGain", "expected a finite gain > 0 in 1/s (alpha)");
    if (!nonNegative(quadraticGain))
        return fieldError("quadraticGain", "expected a finite gain >= 0 in 1/(m s) (beta)");
    if (!positive(maxApproachSpeed))
        return fieldError("maxApproachSpeed", "expected a finite speed > 0 in m/s");
    if (!positive(velocityGain))
        return fieldError("velocityGain", "expected a finite gain > 0 in 1/s");
    if (!positive(repulsionMargin))
        return fieldError("repulsionMargin", "expected a finite distance > 0 in m");
    if (!nonNegative(repulsionGain))
        return fieldError("repulsionGain", "expected a finite speed >= 0 in m/s (0: no repulsion)");
    if (!nonNegative(yawGain))
        return fieldError("yawGain", "expected a finite gain >= 0 in 1/s");
    return Done{};
}

} // namespace swarm::control
