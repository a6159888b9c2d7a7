#pragma once

#include <QString>
#include <QTextStream>

#include <cmath>

namespace swarm::cli {

/// Exit code of a command that could not do its job (docs/architecture.md, Contracts: non-zero,
/// one line on stderr).
constexpr int kExitFailure = 2;

/// Prints "swarmstation-cli: <reason>" on stderr and returns kExitFailure.
inline int fail(const QString &reason)
{
    QTextStream(stderr) << "swarmstation-cli: " << reason << '\n';
    return kExitFailure;
}

/// A length in metres as the tables print it: "12.3 mm", "-" when not a number.
inline QString millimetres(double m)
{
    return std::isfinite(m) ? QStringLiteral("%1 mm").arg(m * 1000.0, 0, 'f', 1) : QStringLiteral("-");
}

} // namespace swarm::cli
