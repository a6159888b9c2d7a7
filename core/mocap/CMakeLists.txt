# Motion-capture frame type and source interface (the NatNet client comes with the engine work).
add_library(swarm_mocap INTERFACE)
add_library(swarm::mocap ALIAS swarm_mocap)
target_sources(swarm_mocap INTERFACE FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}/core FILES MocapFrame.h)
target_include_directories(swarm_mocap INTERFACE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(swarm_mocap INTERFACE Eigen3::Eigen)
