#include "control/CgmresSettings.h"

#include <algorithm>
#include <cmath>

namespace swarm::control {

namespace {

Error settingError(const char *field, const char *expected)
{
    return makeError(QStringLiteral("CgmresSettings.") + QLatin1String(field), QLatin1String(expected));
}

bool positiveFinite(double value)
{
    return std::isfinite(value) && value > 0.0;
}

} // namespace

CgmresSettings formationSolverSettings(const CgmresSettings &settings, int drones)
{
    CgmresSettings s = settings;
    s.trustedResidual =
        std::min(s.maxResidual, s.trustedResidual * std::sqrt(static_cast<double>(std::max(drones, 1))));
    return s;
}

Status validate(const CgmresSettings &s)
{
    if (s.horizonSteps < 1 || s.horizonSteps > 100000)
        return settingError("horizonSteps", "expected an integer in [1, 100000]");
    if (!positiveFinite(s.finalHorizon))
        return settingError("finalHorizon", "expected a positive, finite horizon in seconds");
    if (!std::isfinite(s.horizonGrowthRate))
        return settingError("horizonGrowthRate", "expected a finite rate (<= 0 for a fixed horizon)");
    if (!positiveFinite(s.samplingTime))
        return settingError("samplingTime", "expected a positive, finite period in seconds");
    if (!positiveFinite(s.zeta))
        return settingError("zeta", "expected a positive, finite gain");
    // dF/dt = -zeta F integrated by explicit Euler gives F <- (1 - zeta dt_s) F; it diverges for
    // zeta dt_s >= 2 (the NaN for large zeta dt_s reported in autogenu-jupyter
    // issue #15).
    if (!(s.zeta * s.samplingTime < 2.0))
        return settingError("zeta", "expected zeta * samplingTime < 2 (1 is deadbeat)");
    if (!positiveFinite(s.finiteDifferenceStep) || s.finiteDifferenceStep >= 1.0)
        return settingError("finiteDifferenceStep", "expected a step in (0, 1), typically 1e-6");
    if (s.kmax < 1 || s.kmax > 1000)
        return settingError("kmax", "expected an integer in [1, 1000]");
    if (!positiveFinite(s.maxResidual))
        return settingError("maxResidual", "expected a positive, finite bound");
    if (!positiveFinite(s.trustedResidual) || s.trustedResidual > s.maxResidual)
        return settingError("trustedResidual", "expected a positive bound not above maxResidual");
    if (s.initMaxIterations < 0)
        return settingError("initMaxIterations", "expected a non-negative integer");
    if (!positiveFinite(s.initTolerance))
        return settingError("initTolerance", "expected a positive, finite tolerance");
    if (s.zeroHorizonKmax < 0 || s.zeroHorizonKmax > 1000)
        return settingError("zeroHorizonKmax", "expected an integer in [0, 1000] (0: min(nu, 32))");
    if (s.newtonKmax < 0 || s.newtonKmax > 100000)
        return settingError("newtonKmax", "expected an integer in [0, 100000] (0: kmax)");
    return Done{};
}

} // namespace swarm::control
