foreach(unit attitudestep simulatedcrazyflie simulatedradio simulatedmocap simulatedworld telemetryclient telemetrycache)
    swarm_add_test(NAME tst_${unit} SOURCES tst_${unit}.cpp SimFixture.h RollStepModel.h ../support/HoverStation.h LIBRARIES swarm::sim swarm::engine LABELS integration)
endforeach()
