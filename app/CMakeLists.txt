# Thin mains: swarmstation-cli (headless) and, with the GUI, swarmstation.
add_executable(swarmstation-cli cli/main.cpp cli/CliSupport.h
    cli/SimulateCommand.h cli/SimulateCommand.cpp
    cli/HeadlessFlight.h cli/HeadlessFlight.cpp
    cli/RunStoreArguments.h cli/RunStoreArguments.cpp
    cli/RunsCommand.h cli/RunsCommand.cpp
    cli/MetricsCommand.h cli/MetricsCommand.cpp
    cli/ExportCommand.h cli/ExportCommand.cpp
    cli/ReportCommand.h cli/ReportCommand.cpp)
find_package(SQLite3 REQUIRED)
target_compile_definitions(swarmstation-cli PRIVATE SWARM_VERSION="${PROJECT_VERSION}")
target_link_libraries(swarmstation-cli PRIVATE swarm::sim swarm::engine swarm::log Qt6::Core SQLite::SQLite3
    swarm::compile_options)
target_link_libraries(swarmstation-cli PRIVATE swarm::report Qt6::Widgets)
install(TARGETS swarmstation-cli RUNTIME DESTINATION bin)

if(SWARM_BUILD_TESTS)
    # The headless flight lands every drone (exit code 0 only then).
    add_test(NAME cli_simulate COMMAND swarmstation-cli simulate --seconds 10 --json)
    set_tests_properties(cli_simulate PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "\"all_landed\":true")
    add_test(NAME cli_rejects_bad_option COMMAND swarmstation-cli simulate --drones 0)
    set_tests_properties(cli_rejects_bad_option PROPERTIES LABELS integration WILL_FAIL TRUE)
endif()

# swarmstation: the operator's window (issue 5); the main window and its session are ui/main.
qt_add_executable(swarmstation gui/main.cpp gui/Screenshot.h gui/Screenshot.cpp)
target_compile_definitions(swarmstation PRIVATE SWARM_VERSION="${PROJECT_VERSION}")
target_link_libraries(swarmstation PRIVATE swarm::ui_main Qt6::Widgets swarm::compile_options)
install(TARGETS swarmstation RUNTIME DESTINATION bin)
