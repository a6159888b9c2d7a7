#include "engine/EngineSettings.h"

#include <cmath>
#include <set>

namespace swarm::engine {

namespace {
bool inRange(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }
Error fieldError(const char *field, const QString &what) { return Error{QStringLiteral("engine.%1").arg(QLatin1String(field)), what}; }
} // namespace

Status EngineSettings::validate() const
{
    if (drones.empty())
        return fieldError("drones", QStringLiteral("expected at least one drone"));
    std::set<int> bodies;
    for (std::size_t i = 0; i < drones.size(); ++i) {
        if (!bodies.insert(drones[i].rigidBodyId).second)
            return Error{QStringLiteral("engine.drones[%1].rigidBodyId").arg(i),
                QStringLiteral("rigid body %1 is used by two drones").arg(drones[i].rigidBodyId)};
    }
    if (!inRange(controlPeriod, 0.002, 0.1))
        return fieldError("controlPeriod", QStringLiteral("expected 0.002-0.1 s, got %1").arg(controlPeriod));
    if (!inRange(takeOffSpeed, 0.05, 2.0))
        return fieldError("takeOffSpeed", QStringLiteral("expected 0.05-2 m/s, got %1").arg(takeOffSpeed));
    if (!inRange(landingSpeed, 0.05, 2.0))
        return fieldError("landingSpeed", QStringLiteral("expected 0.05-2 m/s, got %1").arg(landingSpeed));
    if (!inRange(arrivalTolerance, 0.005, 0.5))
        return fieldError("arrivalTolerance", QStringLiteral("expected 0.005-0.5 m, got %1").arg(arrivalTolerance));
    if (!inRange(connectTimeout, 0.1, 60.0))
        return fieldError("connectTimeout", QStringLiteral("expected 0.1-60 s, got %1").arg(connectTimeout));
    if (!inRange(readinessPeriod, 0.01, 5.0))
        return fieldError("readinessPeriod", QStringLiteral("expected 0.01-5 s, got %1").arg(readinessPeriod));
    if (!inRange(armTimeout, 0.05, 10.0))
        return fieldError("armTimeout", QStringLiteral("expected 0.05-10 s, got %1").arg(armTimeout));
    if (!inRange(restartTime, 0.2, 30.0))
        return fieldError("restartTime", QStringLiteral("expected 0.2-30 s, got %1").arg(restartTime));
    if (!inRange(landingMargin, 0.0, 60.0))
        return fieldError("landingMargin", QStringLiteral("expected 0-60 s, got %1").arg(landingMargin));
    if (!inRange(safety.mocapTimeout, 0.0, 5.0))
        return fieldError("safety.mocapTimeout", QStringLiteral("expected 0-5 s, got %1").arg(safety.mocapTimeout));
    if (!inRange(safety.radioTimeout, 0.0, 5.0))
        return fieldError("safety.radioTimeout", QStringLiteral("expected 0-5 s, got %1").arg(safety.radioTimeout));
    if (!inRange(safety.blindDescentThrustRatio, 0.5, 1.0))
        return fieldError("safety.blindDescentThrustRatio", QStringLiteral("expected 0.5-1, got %1").arg(safety.blindDescentThrustRatio));
    if (safety.geofence.isEmpty())
        return fieldError("safety.geofence", QStringLiteral("expected min < max on every axis"));
    return Done{};
}

} // namespace swarm::engine
