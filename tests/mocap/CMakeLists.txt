# core/mocap: the NatNet decoder and frame conversion (unit), the client and the probe against an
# emulated Motive server on loopback UDP (integration, ephemeral ports: safe under ctest -j).
foreach(unit natnetpacket motivetoworld natnetsettings)
    swarm_add_test(NAME tst_${unit} SOURCES tst_${unit}.cpp NatNetTestWriter.h NatNetSdkFrames.h LIBRARIES swarm::mocap LABELS unit)
endforeach()

add_library(swarm_mocap_fake_server STATIC FakeMotiveServer.h FakeMotiveServer.cpp FakeMotiveSettings.h NatNetTestWriter.h)
target_link_libraries(swarm_mocap_fake_server PUBLIC Qt6::Core Qt6::Network PRIVATE swarm::compile_options)
target_include_directories(swarm_mocap_fake_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}) # also the GUI test's Motive
foreach(unit natnetclient natnetprobe)
    swarm_add_test(NAME tst_${unit} SOURCES tst_${unit}.cpp LIBRARIES swarm::mocap swarm_mocap_fake_server LABELS integration)
endforeach()

# swarmstation-cli mocap listen, the real binary against the fake server.
swarm_add_test(NAME tst_cli_mocap SOURCES tst_cli_mocap.cpp LIBRARIES swarm_mocap_fake_server LABELS integration)
target_compile_definitions(tst_cli_mocap PRIVATE SWARM_CLI="$<TARGET_FILE:swarmstation-cli>")
add_dependencies(tst_cli_mocap swarmstation-cli)
