# core/study: missions resized to a study's drone counts, judged on the missions they make.
swarm_add_test(NAME tst_missionresizer SOURCES tst_missionresizer.cpp LIBRARIES swarm::study LABELS unit)
target_compile_definitions(tst_missionresizer PRIVATE SWARM_TEST_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
