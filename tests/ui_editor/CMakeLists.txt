# GUI tests of the formation editor, the controller settings dialog and the runs browser: the
# real widgets driven by objectName under the offscreen platform (swarm_add_test sets it).
swarm_add_test(NAME tst_formationeditor SOURCES tst_formationeditor.cpp WorkspaceHost.h
    LIBRARIES swarm::ui_editor Qt6::Widgets LABELS gui)
target_compile_definitions(tst_formationeditor PRIVATE SWARM_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
swarm_add_test(NAME tst_controllersettings SOURCES tst_controllersettings.cpp
    LIBRARIES swarm::ui_settings swarm::mission Qt6::Widgets LABELS gui)
find_package(SQLite3 REQUIRED)
swarm_add_test(NAME tst_runsbrowser SOURCES tst_runsbrowser.cpp RunsTable.h WorkspaceHost.h
    LIBRARIES swarm::ui_runs swarm::log swarm::session SQLite::SQLite3 Qt6::Widgets LABELS gui)
# The synthetic flights of the report tests: written through the real RunStore.
target_include_directories(tst_runsbrowser PRIVATE ${PROJECT_SOURCE_DIR}/tests/report)
swarm_add_test(NAME tst_studybrowser SOURCES tst_studybrowser.cpp RunsTable.h
    LIBRARIES swarm::ui_runs swarm::log Qt6::Widgets LABELS gui)
target_include_directories(tst_studybrowser PRIVATE ${PROJECT_SOURCE_DIR}/tests/report)
