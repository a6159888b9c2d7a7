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
    TelemetryLogging.h TelemetryLogging.cpp
    TocCache.h TocCache.cpp
    SupervisorInfo.h SupervisorInfo.cpp
    TelemetryClient.h TelemetryClient.cpp TelemetryClientReplies.cpp)
add_library(swarm::radio ALIAS swarm_radio)
swarm_include_root(swarm_radio radio)
target_link_libraries(swarm_radio PUBLIC swarm::util Qt6::Core PRIVATE swarm::compile_options)

# The Crazyradio PA driver on libusb-1.0 (docs/radio.md): scanner, dongle, the RadioLink over real
# dongles. Its own library so that only what drives hardware links libusb.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
add_library(swarm_crazyradio STATIC
    RadioLogging.h RadioLogging.cpp
    UsbTransport.h
    LibusbContext.h LibusbContext.cpp
    LibusbTransport.h LibusbTransport.cpp
    CrazyradioFirmware.h CrazyradioFirmware.cpp
    CrazyradioScanner.h CrazyradioScanner.cpp
    CrazyradioDongle.h CrazyradioDongle.cpp
    CrazyradioLink.h CrazyradioLink.cpp)
add_library(swarm::crazyradio ALIAS swarm_crazyradio)
target_link_libraries(swarm_crazyradio PUBLIC swarm::radio PRIVATE PkgConfig::LIBUSB swarm::compile_options)
install(FILES ${PROJECT_SOURCE_DIR}/resources/udev/99-crazyradio.rules DESTINATION share/swarmstation/udev)
