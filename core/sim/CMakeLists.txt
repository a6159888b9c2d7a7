# The simulated world: drones that speak CRTP, simulated mocap and radio, faults, clocks.
find_package(ZLIB REQUIRED)
add_library(swarm_sim STATIC
    SimulationSettings.h Fault.h
    DownlinkQueue.h DownlinkQueue.cpp
    OnboardParameters.h OnboardParameters.cpp
    FirmwareErrno.h
    OnboardLogging.h OnboardLogging.cpp
    SimulatedCrazyflie.h SimulatedCrazyflie.cpp
    SimulatedRadio.h SimulatedRadio.cpp
    SimulatedMocap.h SimulatedMocap.cpp
    SimulatedWorld.h SimulatedWorld.cpp
    SwarmLayout.h SwarmLayout.cpp)
add_library(swarm::sim ALIAS swarm_sim)
swarm_include_root(swarm_sim sim)
target_link_libraries(swarm_sim
    PUBLIC swarm::vehicle swarm::radio swarm::mocap swarm::util
    PRIVATE swarm::compile_options ZLIB::ZLIB)
