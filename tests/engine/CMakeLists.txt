swarm_add_test(NAME tst_dronestateestimator SOURCES tst_dronestateestimator.cpp LIBRARIES swarm::engine LABELS unit)
swarm_add_test(NAME tst_formationflight SOURCES tst_formationflight.cpp FormationFlight.h EngineRig.h
    LIBRARIES swarm::engine swarm::sim LABELS integration TIMEOUT 600)
swarm_add_test(NAME tst_decentralizedflight SOURCES tst_decentralizedflight.cpp EngineRig.h UplinkTap.h
    LIBRARIES swarm::engine swarm::sim LABELS integration TIMEOUT 300)
swarm_add_test(NAME tst_swarmengine SOURCES tst_swarmengine.cpp EngineRig.h UplinkTap.h LIBRARIES swarm::engine swarm::sim LABELS integration TIMEOUT 300)
swarm_add_test(NAME tst_safetysupervisor SOURCES tst_safetysupervisor.cpp LIBRARIES swarm::engine LABELS unit)
swarm_add_test(NAME tst_droneflight SOURCES tst_droneflight.cpp LIBRARIES swarm::engine LABELS unit)
swarm_add_test(NAME tst_formationmotion SOURCES tst_formationmotion.cpp LIBRARIES swarm::engine LABELS unit)
swarm_add_test(NAME tst_formationloop SOURCES tst_formationloop.cpp LIBRARIES swarm::engine LABELS unit)
swarm_add_test(NAME tst_preflightcheck SOURCES tst_preflightcheck.cpp LIBRARIES swarm::engine LABELS unit)
swarm_add_test(NAME tst_firmwaresupervisor SOURCES tst_firmwaresupervisor.cpp EngineRig.h
    LIBRARIES swarm::engine swarm::sim swarm::vehicle LABELS integration TIMEOUT 300)
swarm_add_test(NAME tst_batterygauge SOURCES tst_batterygauge.cpp EngineRig.h
    LIBRARIES swarm::engine swarm::sim swarm::vehicle LABELS integration TIMEOUT 120)
swarm_add_test(NAME tst_formationjog SOURCES tst_formationjog.cpp EngineRig.h LIBRARIES swarm::engine swarm::sim LABELS integration TIMEOUT 120)
# The potential field and the consensus (thesis §4.3) in closed loop (docs/controller.md).
swarm_add_test(NAME tst_classicalflight SOURCES tst_classicalflight.cpp EngineRig.h UplinkTap.h
    LIBRARIES swarm::engine swarm::sim LABELS integration TIMEOUT 300)
# The collision safety filter keeps the formation clear of airborne drones outside it (docs/controller.md).
swarm_add_test(NAME tst_collisionobstacles SOURCES tst_collisionobstacles.cpp EngineRig.h UplinkTap.h
    LIBRARIES swarm::engine swarm::sim LABELS integration TIMEOUT 120)
