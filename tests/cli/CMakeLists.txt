# swarmstation-cli's run-store commands (runs, metrics, export) run as a user would: the real
# binary through QProcess, on a store written by the real RunStore.
find_package(SQLite3 REQUIRED)

swarm_add_test(NAME tst_cli_data SOURCES tst_cli_data.cpp CliProcess.h ../log/RunStoreTestSupport.h
    LIBRARIES swarm::log SQLite::SQLite3 LABELS integration)
target_include_directories(tst_cli_data PRIVATE ${PROJECT_SOURCE_DIR}/tests/log)
target_compile_definitions(tst_cli_data PRIVATE SWARM_CLI="$<TARGET_FILE:swarmstation-cli>")
add_dependencies(tst_cli_data swarmstation-cli)

# The readers (runs, metrics, export, report) on a read-only archive, and report's --out check.
swarm_add_test(NAME tst_cli_readonly SOURCES tst_cli_readonly.cpp CliProcess.h ../log/ReadOnlyFolder.h ../log/RunStoreTestSupport.h
    LIBRARIES swarm::log SQLite::SQLite3 LABELS integration)
target_include_directories(tst_cli_readonly PRIVATE ${PROJECT_SOURCE_DIR}/tests/log)
target_compile_definitions(tst_cli_readonly PRIVATE SWARM_CLI="$<TARGET_FILE:swarmstation-cli>")
add_dependencies(tst_cli_readonly swarmstation-cli)

# import-crazyswarm on the Crazyswarm2 fixture of tests/mission/data: exit codes, --out, --json.
swarm_add_test(NAME tst_cli_import SOURCES tst_cli_import.cpp LIBRARIES swarm::mission LABELS integration)
target_compile_definitions(tst_cli_import PRIVATE SWARM_CLI="$<TARGET_FILE:swarmstation-cli>"
    SWARM_MISSION_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/mission/data")
add_dependencies(tst_cli_import swarmstation-cli)

# fly --simulate as an operator runs it: --yes flies the default mission, "n" on stdin and a failed
# check keep every drone on the ground (judged on the stored heights and thrusts).
swarm_add_test(NAME tst_cli_fly SOURCES tst_cli_fly.cpp LIBRARIES swarm::log LABELS integration TIMEOUT 400)
target_compile_definitions(tst_cli_fly PRIVATE SWARM_CLI="$<TARGET_FILE:swarmstation-cli>"
    SWARM_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
add_dependencies(tst_cli_fly swarmstation-cli)

# study: 2 controllers x 1 mission x 2 sizes x 1 seed (and a size the mission's diamond refuses),
# judged on the study_runs tags and the runs' samples; bad options refused, naming the option.
swarm_add_test(NAME tst_cli_study SOURCES tst_cli_study.cpp CliProcess.h LIBRARIES SQLite::SQLite3 LABELS integration TIMEOUT 120)
target_compile_definitions(tst_cli_study PRIVATE SWARM_CLI="$<TARGET_FILE:swarmstation-cli>"
    SWARM_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
add_dependencies(tst_cli_study swarmstation-cli)
