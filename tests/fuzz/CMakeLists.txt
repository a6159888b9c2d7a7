# libFuzzer targets, one per decoder of bytes that come from outside the program (docs/building.md,
# "Fuzzing"): each is an executable of the sanitizer build (ASan + UBSan, assertions on), its seed
# corpus in corpus/<target>/. scripts/test runs each for a fixed number of inputs, scripts/fuzz for
# as long as asked.
if(NOT SWARM_FUZZ)
    return()
endif()

# Coverage feedback only in the libraries whose decoders are fuzzed: libFuzzer is blind without it,
# and the rest of the sanitized tests (control, engine, simulator) keep running uninstrumented.
foreach(library swarm_radio swarm_mocap swarm_mission swarm_log)
    target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

# swarm_add_fuzz_target(NAME fuzz_x SOURCES fuzz_x.cpp LIBRARIES lib...)
function(swarm_add_fuzz_target)
    cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBRARIES" ${ARGN})
    add_executable(${ARG_NAME} ${ARG_SOURCES})
    target_compile_options(${ARG_NAME} PRIVATE -fsanitize=fuzzer)
    target_link_options(${ARG_NAME} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${ARG_NAME} PRIVATE swarm::compile_options ${ARG_LIBRARIES})
    add_dependencies(swarm_sanitized_tests ${ARG_NAME})
endfunction()

swarm_add_fuzz_target(NAME fuzz_crtp_downlink SOURCES fuzz_crtp_downlink.cpp LIBRARIES swarm::radio)
swarm_add_fuzz_target(NAME fuzz_crazyradio_ack SOURCES fuzz_crazyradio_ack.cpp LIBRARIES swarm::radio)
swarm_add_fuzz_target(NAME fuzz_telemetry SOURCES fuzz_telemetry.cpp FuzzInput.h LIBRARIES swarm::radio)
swarm_add_fuzz_target(NAME fuzz_toc_cache SOURCES fuzz_toc_cache.cpp FuzzInput.h LIBRARIES swarm::radio)
swarm_add_fuzz_target(NAME fuzz_natnet SOURCES fuzz_natnet.cpp FuzzInput.h LIBRARIES swarm::mocap)
swarm_add_fuzz_target(NAME fuzz_mission_json SOURCES fuzz_mission_json.cpp LIBRARIES swarm::mission)
swarm_add_fuzz_target(NAME fuzz_crazyswarm_yaml SOURCES fuzz_crazyswarm_yaml.cpp FuzzInput.h LIBRARIES swarm::mission)
swarm_add_fuzz_target(NAME fuzz_run_store SOURCES fuzz_run_store.cpp LIBRARIES swarm::log)
