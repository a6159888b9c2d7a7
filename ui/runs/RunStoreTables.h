#pragma once

#include <array>

namespace swarm::ui {

/// A table of the run store (docs/run-store.md, schema version 2) that holds rows of one run.
struct RunTable
{
    const char *name;
    const char *runColumn; ///< the column naming the run: "id" in runs, "run_id" elsewhere
    const char *orderBy;   ///< as swarmstation-cli export orders it
};

/// Children first, the runs row last, so a delete never leaves rows pointing at no run.
inline constexpr std::array<RunTable, 7> kRunTables{{
    {"telemetry", "run_id", "t, drone"},
    {"radio_packets", "run_id", "t, rowid"},
    {"events", "run_id", "t, id"},
    {"timing", "run_id", "t, tick"},
    {"samples", "run_id", "t, drone"},
    {"drones", "run_id", "drone"},
    {"runs", "id", "id"},
}};

} // namespace swarm::ui
