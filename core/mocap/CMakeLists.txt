# Motion capture: the frame type and source interface, and the NatNet (OptiTrack Motive) client
# (docs/mocap.md). POSIX UDP sockets from the client's own thread: no QObject, no event loop.
add_library(swarm_mocap STATIC
    MocapFrame.h
    NatNetMessages.h
    NatNetByteReader.h
    NatNetPacket.h NatNetPacket.cpp
    MotiveToWorld.h MotiveToWorld.cpp
    NatNetSettings.h NatNetSettings.cpp
    NatNetStatistics.h
    UdpSocket.h UdpSocket.cpp
    NatNetClient.h NatNetClient.cpp
    NatNetProbe.h NatNetProbe.cpp)
add_library(swarm::mocap ALIAS swarm_mocap)
swarm_include_root(swarm_mocap mocap)
target_link_libraries(swarm_mocap PUBLIC swarm::util Qt6::Core Eigen3::Eigen PRIVATE swarm::compile_options)
