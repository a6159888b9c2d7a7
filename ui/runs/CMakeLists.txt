# The runs browser (issue 5): the runs of the run store with their formation metrics, comparison,
# CSV export and deleting a run (both core/log's), reports (ui/report).
add_library(swarm_ui_runs STATIC
    RunsLogging.h RunsLogging.cpp
    RunMetricsSummary.h RunMetricsSummary.cpp
    RunComparison.h RunComparison.cpp
    ReportLine.h ReportLine.cpp
    ColumnFit.h ColumnFit.cpp
    RunsBrowser.h RunsBrowser.cpp RunsColumn.h)
add_library(swarm::ui_runs ALIAS swarm_ui_runs)
swarm_include_root(swarm_ui_runs runs)
target_link_libraries(swarm_ui_runs
    PUBLIC swarm::log swarm::util Qt6::Widgets
    PRIVATE swarm::compile_options swarm::report swarm::session)
