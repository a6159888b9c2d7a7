# The reusable C/GMRES solver: OCP interface, single-shooting residual, matrix-free GMRES,
# derivative checker and the update benchmark hook. The formation problem builds on it.
add_library(swarm_control STATIC
    OptimalControlProblem.h
    HorizonSchedule.h
    MatrixFreeGmres.h MatrixFreeGmres.cpp
    SingleShootingResidual.h SingleShootingResidual.cpp
    CgmresSettings.h CgmresSettings.cpp
    CgmresReport.h CgmresReport.cpp
    CgmresSolver.h CgmresSolver.cpp
    DerivativeChecker.h DerivativeChecker.cpp
    UpdateBenchmark.h UpdateBenchmark.cpp
    ForceToAttitude.h ForceToAttitude.cpp
    HoverPidController.h HoverPidController.cpp
    ControllerKind.h ControllerKind.cpp
    FormationController.h
    AccelerationCommand.h AccelerationCommand.cpp
    NeighbourGrid.h NeighbourGrid.cpp
    PotentialFieldSettings.h PotentialFieldSettings.cpp
    PotentialFieldController.h PotentialFieldController.cpp
    ConsensusSettings.h ConsensusSettings.cpp
    ConsensusController.h ConsensusController.cpp
    CollisionSafetySettings.h CollisionSafetySettings.cpp
    CollisionSafetyFilter.h CollisionSafetyFilter.cpp
    HoverPidFormation.h HoverPidFormation.cpp
    FormationProblemSettings.h FormationProblemSettings.cpp
    FormationProblem.h FormationProblem.cpp
    CentralizedMpc.h CentralizedMpc.cpp
    DecentralizedMpcSettings.h DecentralizedMpcSettings.cpp
    PredictedTrajectory.h
    TrajectoryShareStore.h TrajectoryShareStore.cpp
    DroneFormationProblem.h DroneFormationProblem.cpp
    WorkerPool.h WorkerPool.cpp
    DecentralizedMpcController.h DecentralizedMpcController.cpp)
add_library(swarm::control ALIAS swarm_control)
swarm_include_root(swarm_control control)
target_link_libraries(swarm_control
    PUBLIC swarm::util swarm::vehicle Eigen3::Eigen Qt6::Core Threads::Threads
    PRIVATE swarm::compile_options)

# Ipopt (Debian coinor-libipopt-dev) as the peer NLP solver of the formation OCP: the reference
# solution of tst_formationproblem and the baseline of `swarmstation-bench mpc --solver ipopt`.
option(SWARM_WITH_IPOPT "Build the Ipopt solver of the formation OCP (test reference, benchmark peer)" ON)
if(SWARM_WITH_IPOPT)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
    target_sources(swarm_control PRIVATE IpoptFormationSolver.h IpoptFormationSolver.cpp)
    # Ipopt's headers are not clean under the project's warnings: include them as system headers.
    get_target_property(_ipopt_includes PkgConfig::IPOPT INTERFACE_INCLUDE_DIRECTORIES)
    target_include_directories(swarm_control SYSTEM PRIVATE ${_ipopt_includes})
    target_link_libraries(swarm_control PRIVATE PkgConfig::IPOPT)
    target_compile_definitions(swarm_control PUBLIC SWARM_WITH_IPOPT=1)
endif()
