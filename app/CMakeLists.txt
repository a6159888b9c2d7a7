# Thin mains: swarmstation-cli (headless) and, with the GUI, swarmstation.
# `fly` and the pieces it shares with simulate and mocap, as a library: tests/session calls the
# command in process with emulated Crazyradios (tst_cli_fly_hardware).
add_library(swarm_cli_flight STATIC cli/CliSupport.h
    cli/FlyCommand.h cli/FlyCommand.cpp
    cli/OperatorConsole.h cli/OperatorConsole.cpp
    cli/PreflightChecklist.h cli/PreflightChecklist.cpp
    cli/FlightReport.h cli/FlightReport.cpp
    cli/Interrupts.h cli/Interrupts.cpp
    cli/NatNetArguments.h cli/NatNetArguments.cpp
    cli/RunStoreArguments.h cli/RunStoreArguments.cpp)
target_include_directories(swarm_cli_flight PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(swarm_cli_flight PUBLIC swarm::session swarm::engine swarm::log swarm::mocap swarm::crazyradio Qt6::Core
    PRIVATE swarm::compile_options)

add_executable(swarmstation-cli cli/main.cpp
    cli/ProgressReporter.h cli/ProgressReporter.cpp
    cli/SimulateCommand.h cli/SimulateCommand.cpp
    cli/StudyCommand.h cli/StudyCommand.cpp
    cli/RunsCommand.h cli/RunsCommand.cpp
    cli/RadiosCommand.h cli/RadiosCommand.cpp
    cli/MetricsCommand.h cli/MetricsCommand.cpp
    cli/ExportCommand.h cli/ExportCommand.cpp
    cli/MocapCommand.h cli/MocapCommand.cpp
    cli/ReportCommand.h cli/ReportCommand.cpp
    cli/ImportCrazyswarmCommand.h cli/ImportCrazyswarmCommand.cpp)
target_compile_definitions(swarmstation-cli PRIVATE SWARM_VERSION="${PROJECT_VERSION}")
target_link_libraries(swarmstation-cli PRIVATE swarm_cli_flight swarm::session swarm::sim swarm::engine swarm::log Qt6::Core
    swarm::compile_options)
target_link_libraries(swarmstation-cli PRIVATE swarm::mocap) # mocap listen: the NatNet client
target_link_libraries(swarmstation-cli PRIVATE swarm::report Qt6::Widgets)
target_link_libraries(swarmstation-cli PRIVATE swarm::crazyradio) # radios: the libusb driver
target_link_libraries(swarmstation-cli PRIVATE swarm::mission) # import-crazyswarm
target_link_libraries(swarmstation-cli PRIVATE swarm::study)
install(TARGETS swarmstation-cli RUNTIME DESTINATION bin)

if(SWARM_BUILD_TESTS)
    # The default mission into a fresh store (the fixture deletes the last one): it completes and
    # the run is finished (every drone landed). PASS_REGULAR_EXPRESSION ignores the exit code, so
    # the expression asks for both (QJsonDocument writes the keys sorted). tests/session/tst_cli_simulate checks the rest.
    set(cli_simulate_db ${CMAKE_CURRENT_BINARY_DIR}/cli_simulate.db)
    add_test(NAME cli_simulate_clean COMMAND ${CMAKE_COMMAND} -E rm -f ${cli_simulate_db} ${cli_simulate_db}-wal ${cli_simulate_db}-shm)
    set_tests_properties(cli_simulate_clean PROPERTIES LABELS integration FIXTURES_SETUP cli_simulate_db)
    add_test(NAME cli_simulate COMMAND swarmstation-cli simulate --db ${cli_simulate_db} --json)
    set_tests_properties(cli_simulate PROPERTIES LABELS integration FIXTURES_REQUIRED cli_simulate_db
        PASS_REGULAR_EXPRESSION "\"session\":{\"abort_reason\":null,\"completed\":true,[^}]*\"status\":\"finished\"")
    add_test(NAME cli_rejects_bad_option COMMAND swarmstation-cli simulate --drones 0)
    set_tests_properties(cli_rejects_bad_option PROPERTIES LABELS integration WILL_FAIL TRUE)
    add_dependencies(swarm_sanitized_tests swarmstation-cli)
endif()

# swarmstation: the operator's window (issue 5); the main window and its session are ui/main.
qt_add_executable(swarmstation gui/main.cpp gui/Screenshot.h gui/Screenshot.cpp)
target_compile_definitions(swarmstation PRIVATE SWARM_VERSION="${PROJECT_VERSION}")
target_link_libraries(swarmstation PRIVATE swarm::ui_main Qt6::Widgets swarm::compile_options)
install(TARGETS swarmstation RUNTIME DESTINATION bin)
