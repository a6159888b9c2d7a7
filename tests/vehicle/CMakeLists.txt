foreach(unit quadrotordynamics thrustmap mixer commander supervisor vehicleparameters)
    swarm_add_test(NAME tst_${unit} SOURCES tst_${unit}.cpp LIBRARIES swarm::vehicle LABELS unit)
endforeach()
