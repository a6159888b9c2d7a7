#include "control/DecentralizedMpcSettings.h"

#include <cmath>

namespace swarm::control {

namespace {

Error fieldError(const char *field, const QString &expected)
{
    return makeError(QStringLiteral("DecentralizedMpcSettings.") + QLatin1String(field), expected);
}

} // namespace

Status DecentralizedMpcSettings::validate() const
{
    if (!(std::isfinite(sensingRadius) && sensingRadius > 0.0))
        return fieldError("sensingRadius", QStringLiteral("expected a positive, finite radius in m"));
    if (maxNeighbours < 0)
        return fieldError("maxNeighbours", QStringLiteral("expected 0 (every drone sensed) or a positive count"));
    if (shareDelay < 0 || shareDelay > kMaxShareDelay)
        return fieldError("shareDelay", QStringLiteral("expected 0-%1 ticks").arg(kMaxShareDelay));
    if (!(std::isfinite(shareLoss) && shareLoss >= 0.0 && shareLoss <= 1.0))
        return fieldError("shareLoss", QStringLiteral("expected a probability in [0, 1]"));
    if (workers < 0 || workers > kMaxWorkers)
        return fieldError("workers", QStringLiteral("expected 0 (one per core) to %1 threads").arg(kMaxWorkers));
    return Done{};
}

} // namespace swarm::control
