# Quadrotor dynamics, Crazyflie parameters and thrust maps, and the onboard firmware model.
add_library(swarm_vehicle STATIC
    StandardGravity.h
    VehicleParameters.h VehicleParameters.cpp
    FirmwareVersion.h FirmwareVersion.cpp
    ThrustMap.h ThrustMap.cpp
    QuadrotorDynamics.h QuadrotorDynamics.cpp
    Pid.h Pid.cpp
    AttitudeController.h AttitudeController.cpp
    Mixer.h Mixer.cpp
    Commander.h Commander.cpp
    Supervisor.h Supervisor.cpp
    Battery.h Battery.cpp
    BatteryGauge.h BatteryGauge.cpp
    OnboardFirmware.h OnboardFirmware.cpp)
add_library(swarm::vehicle ALIAS swarm_vehicle)
swarm_include_root(swarm_vehicle vehicle)
target_link_libraries(swarm_vehicle PUBLIC swarm::util Eigen3::Eigen Qt6::Core PRIVATE swarm::compile_options)
