swarm_add_test(NAME tst_dronestateestimator SOURCES tst_dronestateestimator.cpp LIBRARIES swarm::engine LABELS unit)
