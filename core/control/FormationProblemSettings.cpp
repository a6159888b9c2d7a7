#include "control/FormationProblemSettings.h"

#include <cmath>
#include <numbers>

namespace swarm::control {

namespace {

Error fieldError(const char *field, const char *expected)
{
    return makeError(QStringLiteral("FormationProblemSettings.") + QLatin1String(field),
                     QLatin1String(expected));
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool nonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

} // namespace

Status FormationProblemSettings::validate() const
{
    if (!positive(mass))
        return fieldError("mass", "expected a positive, finite mass in kg");
    if (!positive(gravity))
        return fieldError("gravity", "expected a positive, finite acceleration in m/s^2");
    struct Weight { const char *name; double value; };
    const Weight stateWeights[] = {
        {"positionWeight", positionWeight}, {"velocityWeight", velocityWeight},
        {"yawWeight", yawWeight}, {"terminalPositionWeight", terminalPositionWeight},
        {"terminalVelocityWeight", terminalVelocityWeight}, {"terminalYawWeight", terminalYawWeight},
        {"collisionWeight", collisionWeight}, {"tiltWeight", tiltWeight}};
    for (const Weight &w : stateWeights)
        if (!nonNegative(w.value))
            return fieldError(w.name, "expected a finite weight >= 0");
    // R > 0 keeps H_uu positive definite, so F_U is nonsingular (thesis §4.4 needs F_U^-1).
    if (!positive(accelerationWeight))
        return fieldError("accelerationWeight", "expected a finite weight > 0 (F_U must be nonsingular)");
    if (!positive(yawRateWeight))
        return fieldError("yawRateWeight", "expected a finite weight > 0 (F_U must be nonsingular)");
    if (!positive(collisionRadius))
        return fieldError("collisionRadius", "expected a positive, finite radius in m");
    if (!(std::isfinite(maxTilt) && maxTilt > 0.0 && maxTilt < 0.5 * std::numbers::pi))
        return fieldError("maxTilt", "expected an angle in (0, pi/2) rad");
    if (!nonNegative(maxSpeed))
        return fieldError("maxSpeed", "expected a finite speed >= 0 in m/s");
    if (!positive(cullingHorizon))
        return fieldError("cullingHorizon", "expected a positive, finite horizon in s (>= the solver's Tf)");
    if (!nonNegative(neighbourSlack))
        return fieldError("neighbourSlack", "expected a finite distance >= 0 in m");
    return Done{};
}

} // namespace swarm::control
