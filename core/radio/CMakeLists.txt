# CRTP codec, Crazyradio USB protocol, radio URIs and the link interface. No Qt Widgets.
add_library(swarm_radio STATIC
    CrtpPacket.h CrtpPacket.cpp
    CrtpMessages.h CrtpUplinkCodec.cpp CrtpDownlinkCodec.cpp
    CrtpWireIds.h CrtpPayload.h CrtpPayload.cpp
    QuaternionCompression.h QuaternionCompression.cpp
    CrazyradioProtocol.h CrazyradioProtocol.cpp
    RadioUri.h RadioUri.cpp
    LinkStatistics.h LinkStatistics.cpp
    RadioLink.h
    LogVariableType.h LogVariableType.cpp
    TelemetryBlock.h TelemetryBlock.cpp
    TelemetryClient.h TelemetryClient.cpp TelemetryClientReplies.cpp)
add_library(swarm::radio ALIAS swarm_radio)
target_include_directories(swarm_radio PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(swarm_radio PUBLIC swarm::util Qt6::Core PRIVATE swarm::compile_options)
