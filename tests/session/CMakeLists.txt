# Flight sessions: missions flown by the engine on the simulated world, recorded in the run store.
swarm_add_test(NAME tst_runrecorder SOURCES tst_runrecorder.cpp LIBRARIES swarm::session LABELS unit)
swarm_add_test(NAME tst_missionflight SOURCES tst_missionflight.cpp LIBRARIES swarm::session LABELS integration TIMEOUT 300)
target_compile_definitions(tst_missionflight PRIVATE SWARM_TEST_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
# The collision cases (head-on swap, square -> diamond crossing, through the centre) for every
# controller, on the simulator's true positions (docs/controller.md, "Collision safety").
swarm_add_test(NAME tst_collisioncases SOURCES tst_collisioncases.cpp LIBRARIES swarm::session LABELS integration TIMEOUT 300)
target_compile_definitions(tst_collisioncases PRIVATE SWARM_TEST_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
swarm_add_test(NAME tst_safetyrules SOURCES tst_safetyrules.cpp LIBRARIES swarm::session LABELS integration TIMEOUT 300)
# Every fault, in hover and in formation, on the default and the thesis vehicle set, judged on the
# simulator's true positions and motor commands (docs/engine.md, "Faults").
# A drone that fails its pre-flight check stays on the ground, the others fly the mission.
swarm_add_test(NAME tst_preflight SOURCES tst_preflight.cpp LIBRARIES swarm::session LABELS integration TIMEOUT 300)
swarm_add_test(NAME tst_faultmatrix SOURCES tst_faultmatrix.cpp LIBRARIES swarm::session LABELS integration TIMEOUT 600)

# swarmstation-cli simulate as a user runs it (the real binary through QProcess): bad input, --json,
# the default store, Ctrl-C; and a real-time run killed with SIGKILL, reopened.
swarm_add_test(NAME tst_cli_simulate SOURCES tst_cli_simulate.cpp LIBRARIES swarm::log LABELS integration TIMEOUT 300)
target_compile_definitions(tst_cli_simulate PRIVATE SWARM_CLI="$<TARGET_FILE:swarmstation-cli>"
    SWARM_SESSION_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data" SWARM_TEST_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
add_dependencies(tst_cli_simulate swarmstation-cli)
swarm_add_test(NAME tst_realtimecrash SOURCES tst_realtimecrash.cpp LIBRARIES swarm::log LABELS integration TIMEOUT 120)
target_compile_definitions(tst_realtimecrash PRIVATE SWARM_CLI="$<TARGET_FILE:swarmstation-cli>")
add_dependencies(tst_realtimecrash swarmstation-cli)

# HardwareSession without hardware: real libusb with no dongle, emulated dongles (tests/radio) and
# an emulated Motive server (tests/mocap) on loopback with ephemeral ports, faults refused.
swarm_add_test(NAME tst_hardwaresession SOURCES tst_hardwaresession.cpp
    LIBRARIES swarm::session swarm_emulated_crazyradio swarm_mocap_fake_server LABELS integration TIMEOUT 120)

# swarmstation-cli fly in process on emulated dongles with simulated Crazyflies behind them and an
# emulated Motive server: a failed check is named, and nothing takes off (bytes on the wire, the
# simulated drones' true state).
swarm_add_test(NAME tst_cli_fly_hardware SOURCES tst_cli_fly_hardware.cpp EmulatedCrazyflies.h EmulatedCrazyflies.cpp
    LIBRARIES swarm_cli_flight swarm_emulated_crazyradio swarm_mocap_fake_server LABELS integration TIMEOUT 120)
target_compile_definitions(tst_cli_fly_hardware PRIVATE SWARM_TEST_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
