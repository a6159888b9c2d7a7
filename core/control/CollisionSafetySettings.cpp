#include "control/CollisionSafetySettings.h"

#include <cmath>

namespace swarm::control {

namespace {

Error safetySettingError(const char *field, const char *expected)
{
    return makeError(QStringLiteral("CollisionSafetySettings.") + QLatin1String(field), QLatin1String(expected));
}

} // namespace

Status validate(const CollisionSafetySettings &s)
{
    if (!std::isfinite(s.radiusFactor) || s.radiusFactor <= 0.0 || s.radiusFactor > 3.0)
        return safetySettingError("radiusFactor", "expected a multiple of R_r in (0, 3]");
    if (!std::isfinite(s.barrierRate) || s.barrierRate <= 0.0 || s.barrierRate > 50.0)
        return safetySettingError("barrierRate", "expected a rate in (0, 50] 1/s");
    if (!std::isfinite(s.sideStepGain) || s.sideStepGain < 0.0 || s.sideStepGain > 10.0)
        return safetySettingError("sideStepGain", "expected a gain in [0, 10] (0: no right-hand rule)");
    if (!std::isfinite(s.cullDistance) || s.cullDistance <= 0.0 || s.cullDistance > 100.0)
        return safetySettingError("cullDistance", "expected a distance in (0, 100] m");
    return Done{};
}

} // namespace swarm::control
