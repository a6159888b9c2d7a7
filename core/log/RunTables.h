#pragma once

#include <span>

namespace swarm::log {

/// How a column's value is written out (CSV export): the SQLite storage class it holds.
enum class ColumnKind {
    Real,
    Integer,
    Text,
    Blob
};

/// A column of a table that holds a run's rows, with the unit a reader needs.
struct RunColumn
{
    const char *name;
    ColumnKind kind;
    const char *meaning;  ///< unit and values, as docs/run-store.md gives them; "" for the obvious
    int sinceVersion = 1; ///< schema version that added it (core/log/Schema.cpp)
};

/// A table of the run store that holds rows of one run.
struct RunTable
{
    const char *name;
    const char *runColumn; ///< the column naming the run: "id" in runs, "run_id" elsewhere
    const char *orderBy;   ///< the order of its rows in an export
    const char *about;
    std::span<const RunColumn> columns; ///< every column, in the schema's order
    int sinceVersion = 1;
};

/// The tables of the current schema (core/log/Schema.cpp) that hold one run's rows, in the order
/// of docs/run-store.md: runs first, then the tables that point at it. The export writes one CSV
/// per table from this list, the deleter deletes from every table in it (in reverse, children
/// first), and tests/log/tst_runschema checks it against the columns of a freshly created store,
/// so a migration that adds a table or column without adding it here fails a test.
std::span<const RunTable> runTables();

} // namespace swarm::log
