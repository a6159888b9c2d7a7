# Flight sessions: missions flown by the engine on the simulated world, recorded in the run store.
swarm_add_test(NAME tst_missionflight SOURCES tst_missionflight.cpp LIBRARIES swarm::session LABELS integration TIMEOUT 300)
swarm_add_test(NAME tst_safetyrules SOURCES tst_safetyrules.cpp LIBRARIES swarm::session LABELS integration TIMEOUT 300)
