# The controller engine: state estimation from mocap, control loops, safety (issue "engine").
add_library(swarm_engine STATIC
    DroneStateEstimator.h DroneStateEstimator.cpp
    SwarmTracker.h SwarmTracker.cpp
    RpytOutput.h RpytOutput.cpp
    ForceBiasEstimator.h ForceBiasEstimator.cpp
    ControlStep.h
    FormationLoop.h FormationLoop.cpp
    FormationControllerFactory.h FormationControllerFactory.cpp
    FlightState.h FlightState.cpp
    DroneFlight.h DroneFlight.cpp
    EngineCommand.h CommandQueue.h CommandQueue.cpp
    EngineObserver.h
    EngineSettings.h EngineSettings.cpp
    SafetySettings.h SafetySupervisor.h SafetySupervisor.cpp
    DronePilot.h DronePilot.cpp
    HoverThrustLearner.h HoverThrustLearner.cpp
    PreflightSettings.h PreflightCheck.h PreflightCheck.cpp PoseWindow.h
    FlightFailureDetector.h FlightFailureDetector.cpp
    FormationMotion.h FormationMotion.cpp
    FormationManager.h FormationManager.cpp
    SwarmEngine.h SwarmEngine.cpp SwarmEngineCommands.cpp SwarmEngineSafety.cpp SwarmEnginePreflight.cpp
    SwarmEngineSupervisor.cpp
    EngineRunner.h EngineRunner.cpp
    EngineSnapshot.h EngineSnapshot.cpp)
add_library(swarm::engine ALIAS swarm_engine)
swarm_include_root(swarm_engine engine)
target_link_libraries(swarm_engine
    PUBLIC swarm::control swarm::formation swarm::radio swarm::mocap swarm::vehicle
    PRIVATE swarm::compile_options)
