#pragma once

#include <QString>
#include <QTextStream>

namespace swarm::cli {

/// Exit code of a command that could not do its job (design.md: non-zero, one line on stderr).
constexpr int kExitFailure = 2;

/// Prints "swarmstation-cli: <reason>" on stderr and returns kExitFailure.
inline int fail(const QString &reason)
{
    QTextStream(stderr) << "swarmstation-cli: " << reason << '\n';
    return kExitFailure;
}

} // namespace swarm::cli
