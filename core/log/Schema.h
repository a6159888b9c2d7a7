#pragma once

#include "util/Result.h"

#include <span>

namespace swarm::log {

class SqliteConnection;

/// One schema step: the SQL that takes a file from toVersion - 1 to toVersion.
struct Migration
{
    int toVersion;
    const char *description;
    const char *sql;
};

/// The migrations this build knows, in order; the last one's toVersion is the current version.
std::span<const Migration> builtInMigrations();
int currentSchemaVersion();

/// Version recorded in schema_version (0 for an empty file).
Result<int> schemaVersion(SqliteConnection &db);

/// Applies every migration newer than the file's version, each in its own transaction, recording
/// it in schema_version and PRAGMA user_version. A file newer than `migrations` is refused (an
/// older SwarmStation must not write into a format it does not know).
Status migrate(SqliteConnection &db, std::span<const Migration> migrations = builtInMigrations());

} // namespace swarm::log
