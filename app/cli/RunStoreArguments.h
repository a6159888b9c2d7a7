#pragma once

// The command-line pieces the run-store commands (runs, metrics, export, and simulate and fly
// that record) share: --db with its default, --run, parsing with one-line errors (docs/architecture.md, "Errors").

#include "log/RunReader.h"
#include "util/Result.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QStringList>

#include <optional>

namespace swarm::cli {

/// session::defaultRunStorePath(): where `simulate` and the GUI record their runs.
QString defaultRunStorePath();

/// --db FILE, defaulting to defaultRunStorePath().
QCommandLineOption runStoreOption();
/// --run ID (required by the commands that take it).
QCommandLineOption runIdOption();

/// Parses `arguments` (arguments[0] is "swarmstation-cli <command>"). Returns an exit code when
/// the command must stop: 0 after printing --help, kExitFailure after a one-line error (unknown
/// option, missing value, stray argument); nothing when the command should go on. Up to
/// `positionals` positional arguments are the command's (checking how many it needs is its job).
std::optional<int> parseArguments(QCommandLineParser &parser, const QCommandLineOption &help,
                                  const QStringList &arguments, qsizetype positionals = 0);

/// The value of --db for a command that records (simulate, fly): the absolute path, with the
/// store's folder created (the default one does not exist before the first run).
Result<QString> runStoreToRecordInto(const QString &path);

/// Opens the run store read-only. A missing file is an error; nothing is ever created.
Result<log::RunReader> openRunStore(const QString &path);

/// The value of --run: a whole number >= 1, else an error that quotes it.
Result<qint64> parseRunId(const QCommandLineParser &parser, const QCommandLineOption &run);

/// The run's row, or "<file>: no run 7 in this store".
Result<log::RunSummary> findRun(log::RunReader &reader, qint64 runId);

} // namespace swarm::cli
