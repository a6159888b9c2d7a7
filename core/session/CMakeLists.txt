# A flight session: a mission flown by the engine on the simulated world (or hardware), its
# script of phases, and the run store recording it. Uses engine, mission, log, sim and, for
# hardware, the Crazyradio driver and the NatNet client; nothing below depends on it.
add_library(swarm_session STATIC
    EngineConfiguration.h EngineConfiguration.cpp
    SessionResult.h SessionResult.cpp
    FlightSession.h
    RunRecorder.h RunRecorder.cpp
    RecordedRun.h RecordedRun.cpp
    TakeOffGate.h TakeOffGate.cpp
    MissionScript.h MissionScript.cpp
    WorldSetup.h WorldSetup.cpp
    SimulatedSession.h SimulatedSession.cpp
    HardwareOptions.h
    HardwareSession.h HardwareSession.cpp
    RunStoreLocation.h RunStoreLocation.cpp)
add_library(swarm::session ALIAS swarm_session)
swarm_include_root(swarm_session session)
target_compile_definitions(swarm_session PRIVATE SWARM_VERSION="${PROJECT_VERSION}")
target_link_libraries(swarm_session
    PUBLIC swarm::engine swarm::mission swarm::log swarm::sim swarm::crazyradio swarm::mocap
    PRIVATE swarm::compile_options)
