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
    HoverPidController.h HoverPidController.cpp)
add_library(swarm::control ALIAS swarm_control)
target_include_directories(swarm_control PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(swarm_control
    PUBLIC swarm::util swarm::vehicle Eigen3::Eigen Qt6::Core
    PRIVATE swarm::compile_options)
