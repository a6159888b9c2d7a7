# The SQLite run store (docs/run-store.md): schema and migrations, the tables of a run, the writer
# thread, the reader, the CSV export and deleting a run; the formation metrics computed from it
# (docs/metrics.md). The only library that talks to SQLite.
find_package(SQLite3 REQUIRED)

add_library(swarm_log STATIC
    RunRecords.h RunRecords.cpp
    SqliteConnection.h SqliteConnection.cpp
    Schema.h Schema.cpp
    RunTables.h RunTables.cpp
    RecordQueue.h
    RunStoreWriter.h RunStoreWriter.cpp
    RunStore.h RunStore.cpp
    RunReader.h RunReader.cpp
    RunCsvExporter.h RunCsvExporter.cpp
    RunDeleter.h RunDeleter.cpp
    IngestBenchmark.h IngestBenchmark.cpp
    MetricsTicks.h MetricsTicks.cpp
    FormationEpisodes.h FormationEpisodes.cpp
    TimingSummary.h TimingSummary.cpp
    FormationMetrics.h FormationMetrics.cpp FormationMetricsJson.cpp
    StudyStore.h StudyStore.cpp
    StudyRunMetrics.h StudyRunMetrics.cpp
    StudySummary.h StudySummary.cpp)
add_library(swarm::log ALIAS swarm_log)
swarm_include_root(swarm_log log)
target_link_libraries(swarm_log
    PUBLIC swarm::engine swarm::util Qt6::Core
    PRIVATE swarm::compile_options SQLite::SQLite3)
