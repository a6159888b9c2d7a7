# core/mission: mission files, their errors, the examples under resources/missions, round trip.
swarm_add_test(NAME tst_mission
    SOURCES tst_mission.cpp
    LIBRARIES swarm::mission
    LABELS unit)
# Fallback when the test runs outside ctest (ctest sets SWARM_RESOURCE_DIR).
target_compile_definitions(tst_mission PRIVATE SWARM_TEST_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")

# core/mission/CrazyswarmImport (named for ctest -R mission): Crazyswarm2 swarm files (tests/mission/data/crazyflies.yaml) into missions.
swarm_add_test(NAME tst_missionimport
    SOURCES tst_missionimport.cpp
    LIBRARIES swarm::mission
    LABELS unit)
target_compile_definitions(tst_missionimport PRIVATE SWARM_MISSION_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
