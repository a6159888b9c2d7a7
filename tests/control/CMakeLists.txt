# Tests of the C/GMRES solver (core/control) and a rough update-time benchmark.
swarm_add_test(NAME tst_cgmressolver
    SOURCES tst_cgmressolver.cpp TestProblems.h LinearQuadraticProblem.h ToyProblems.h ToySwarmProblem.h
    LIBRARIES swarm::control
    LABELS unit)
swarm_add_test(NAME tst_derivativechecker
    SOURCES tst_derivativechecker.cpp TestProblems.h LinearQuadraticProblem.h ToyProblems.h ToySwarmProblem.h
    LIBRARIES swarm::control
    LABELS unit)
# Its own executable: it interposes malloc for the whole process.
swarm_add_test(NAME tst_cgmresallocation
    SOURCES tst_cgmresallocation.cpp TestProblems.h LinearQuadraticProblem.h ToyProblems.h ToySwarmProblem.h
    LIBRARIES swarm::control
    LABELS unit)
swarm_add_test(NAME bench_cgmres
    SOURCES bench_cgmres.cpp ToySwarmProblem.h
    LIBRARIES swarm::control
    LABELS bench)
swarm_add_test(NAME tst_forcetoattitude SOURCES tst_forcetoattitude.cpp LIBRARIES swarm::control LABELS unit)
swarm_add_test(NAME tst_formationproblem
    SOURCES tst_formationproblem.cpp
    LIBRARIES swarm::control
    LABELS unit)
# The decentralized MPC (docs/controller.md, "Decentralized MPC").
swarm_add_test(NAME tst_droneformationproblem SOURCES tst_droneformationproblem.cpp LIBRARIES swarm::control LABELS unit)
swarm_add_test(NAME tst_trajectorysharestore SOURCES tst_trajectorysharestore.cpp LIBRARIES swarm::control LABELS unit)
swarm_add_test(NAME tst_decentralizedmpc SOURCES tst_decentralizedmpc.cpp LIBRARIES swarm::control LABELS unit)
