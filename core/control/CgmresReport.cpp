#include "control/CgmresReport.h"

namespace swarm::control {

const char *toString(CgmresStatus status)
{
    switch (status) {
    case CgmresStatus::Ok:
        return "ok";
    case CgmresStatus::Untrusted:
        return "untrusted";
    case CgmresStatus::RejectedInvalidArgument:
        return "rejected-invalid-argument";
    case CgmresStatus::RejectedNonFiniteState:
        return "rejected-non-finite-state";
    case CgmresStatus::RejectedNonFiniteProblemOutput:
        return "rejected-non-finite-problem-output";
    case CgmresStatus::RejectedResidualBound:
        return "rejected-residual-bound";
    case CgmresStatus::RejectedGmresBreakdown:
        return "rejected-gmres-breakdown";
    case CgmresStatus::RejectedNonFiniteSolution:
        return "rejected-non-finite-solution";
    }
    return "unknown";
}

QString CgmresReport::describe() const
{
    QString text = QStringLiteral("%1 at t=%2 s (T=%3 s): ||F||=%4, GMRES %5 -> %6 in %7 iterations")
                       .arg(QLatin1String(toString(status)))
                       .arg(time, 0, 'g', 9)
                       .arg(horizon, 0, 'g', 6)
                       .arg(optimalityResidual, 0, 'g', 6)
                       .arg(gmresInitialResidual, 0, 'g', 6)
                       .arg(gmresResidual, 0, 'g', 6)
                       .arg(gmresIterations);
    if (newtonIterations > 0)
        text += QStringLiteral(", %1 Newton iterations").arg(newtonIterations);
    if (faultStage >= 0)
        text += QStringLiteral(", first non-finite value from %1 at grid point %2")
                    .arg(QLatin1String(faultFunction))
                    .arg(faultStage);
    if (reason != nullptr && *reason != '\0')
        text += QStringLiteral(": ") + QLatin1String(reason);
    return text;
}

Error CgmresReport::toError() const
{
    return makeError(QStringLiteral("CgmresSolver"), describe());
}

} // namespace swarm::control
