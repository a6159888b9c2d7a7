#pragma once

// swarmstation-cli run as a user runs it: the real binary through QProcess, for the CLI tests.

#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>

namespace swarm::test {

/// What one run of the CLI printed and returned; exitCode -1 when it did not exit normally in time.
struct CliResult
{
    int exitCode = -1;
    QString out;
    QString err;
};

/// Runs `program` with `arguments`, XDG_DATA_HOME at `dataHome` (the default run store lives
/// under it: a test never touches the user's), and waits at most `timeoutMs`.
inline CliResult runCli(const QString &program, const QStringList &arguments, const QString &dataHome,
                        int timeoutMs = 120000)
{
    QProcess process;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XDG_DATA_HOME"), dataHome);
    process.setProcessEnvironment(env);
    process.start(program, arguments);
    CliResult result;
    if (!process.waitForFinished(timeoutMs) || process.exitStatus() != QProcess::NormalExit)
        return result;
    result.exitCode = process.exitCode();
    result.out = QString::fromUtf8(process.readAllStandardOutput());
    result.err = QString::fromUtf8(process.readAllStandardError());
    return result;
}

} // namespace swarm::test
