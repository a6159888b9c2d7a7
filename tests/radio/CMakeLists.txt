# Unit tests of core/radio: CRTP packets and codec, the Crazyradio USB protocol, radio URIs, link statistics,
# the telemetry log block's decoding, the log TOC cache.
swarm_add_test(NAME tst_crtppacket SOURCES tst_crtppacket.cpp LIBRARIES swarm::radio LABELS unit)
swarm_add_test(NAME tst_crtpcodec SOURCES tst_crtpcodec.cpp LIBRARIES swarm::radio LABELS unit)
swarm_add_test(NAME tst_crazyradioprotocol SOURCES tst_crazyradioprotocol.cpp LIBRARIES swarm::radio LABELS unit)
swarm_add_test(NAME tst_radiouri SOURCES tst_radiouri.cpp LIBRARIES swarm::radio LABELS unit)
swarm_add_test(NAME tst_linkstatistics SOURCES tst_linkstatistics.cpp LIBRARIES swarm::radio LABELS unit)
swarm_add_test(NAME tst_telemetryblock SOURCES tst_telemetryblock.cpp LIBRARIES swarm::radio LABELS unit)
swarm_add_test(NAME tst_toccache SOURCES tst_toccache.cpp LIBRARIES swarm::radio LABELS unit)
swarm_add_test(NAME tst_supervisorinfo SOURCES tst_supervisorinfo.cpp LIBRARIES swarm::radio LABELS unit)

# The Crazyradio driver (swarm::crazyradio) against an emulated dongle, and the real scan.
add_library(swarm_emulated_crazyradio STATIC EmulatedCrazyradio.h EmulatedCrazyradio.cpp)
target_link_libraries(swarm_emulated_crazyradio PUBLIC swarm::radio PRIVATE swarm::compile_options)
target_include_directories(swarm_emulated_crazyradio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
swarm_add_test(NAME tst_crazyradiodongle SOURCES tst_crazyradiodongle.cpp
    LIBRARIES swarm::crazyradio swarm_emulated_crazyradio LABELS unit)
swarm_add_test(NAME tst_crazyradiolink SOURCES tst_crazyradiolink.cpp
    LIBRARIES swarm::crazyradio swarm_emulated_crazyradio LABELS integration TIMEOUT 60)
swarm_add_test(NAME tst_crazyradioscanner SOURCES tst_crazyradioscanner.cpp LIBRARIES swarm::crazyradio LABELS unit)
target_compile_definitions(tst_crazyradioscanner PRIVATE SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `swarmstation-cli radios` through the real binary.
swarm_add_test(NAME tst_cli_radios SOURCES tst_cli_radios.cpp LABELS integration TIMEOUT 120)
target_compile_definitions(tst_cli_radios PRIVATE SWARM_CLI="$<TARGET_FILE:swarmstation-cli>")
add_dependencies(tst_cli_radios swarmstation-cli)

# A real dongle and a real Crazyflie (SWARM_HARDWARE_URI): pings only, flies nothing. Never in CI.
swarm_add_test(NAME tst_crazyradiohardware SOURCES tst_crazyradiohardware.cpp LIBRARIES swarm::crazyradio LABELS hardware)
