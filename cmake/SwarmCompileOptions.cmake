# One INTERFACE target carries every flag and define the project shares, so no target edits
# CMAKE_CXX_FLAGS and every library and executable gets the same warnings.
add_library(swarm_compile_options INTERFACE)
add_library(swarm::compile_options ALIAS swarm_compile_options)

target_compile_options(swarm_compile_options INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual -Wnull-dereference
    -Wimplicit-fallthrough)
target_compile_definitions(swarm_compile_options INTERFACE
    QT_DISABLE_DEPRECATED_BEFORE=0x060400
    QT_NO_CAST_FROM_ASCII
    QT_NO_URL_CAST_FROM_STRING
    QT_NO_NARROWING_CONVERSIONS_IN_CONNECT
    EIGEN_MPL2_ONLY)

if(SWARM_SANITIZE)
    # -fsanitize=float-cast-overflow is part of "undefined" in clang but not in g++; name it so both
    # compilers catch a float converted to an integer it does not fit (C++20 [conv.fpint]).
    target_compile_options(swarm_compile_options INTERFACE
        -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
        -fno-sanitize-recover=all
        # The sanitizer stage is a Debug build so that every assert and Q_ASSERT runs (no NDEBUG, no
        # QT_NO_DEBUG); -O1 keeps the numeric tests (C/GMRES, simulated flights) from running
        # several times slower than optimised code would.
        $<$<CONFIG:Debug>:-O1>
        # Line tables are all a sanitizer report needs (file:line of every frame); full debug info
        # made the objects 3.5 times larger and each compile 10 % slower, and the stage links about
        # a hundred executables.
        $<$<AND:$<CONFIG:Debug>,$<CXX_COMPILER_ID:Clang>>:-gline-tables-only>)
    target_link_options(swarm_compile_options INTERFACE -fsanitize=address,undefined,float-cast-overflow)
endif()

# libFuzzer targets (tests/fuzz, docs/building.md): clang only, part of the sanitizer build.
if(SWARM_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(swarm_fuzz_default ON)
else()
    set(swarm_fuzz_default OFF)
endif()
option(SWARM_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" ${swarm_fuzz_default})

# Everything the sanitizer stage of scripts/test runs: the unit and integration tests that are not
# GUI tests (ctest -L 'unit|integration' -LE gui). That stage builds only this target, so it does
# not compile the widgets, the GUI tests and the benchmarks a second time.
add_custom_target(swarm_sanitized_tests)

# Adds one Qt Test executable per unit and registers it with ctest under the given labels.
#   swarm_add_test(NAME tst_x SOURCES a.cpp LIBRARIES lib... LABELS unit)
function(swarm_add_test)
    cmake_parse_arguments(ARG "" "NAME;TIMEOUT" "SOURCES;LIBRARIES;LABELS" ${ARGN})
    add_executable(${ARG_NAME} ${ARG_SOURCES})
    target_link_libraries(${ARG_NAME} PRIVATE Qt6::Test swarm::compile_options ${ARG_LIBRARIES})
    add_test(NAME ${ARG_NAME} COMMAND ${ARG_NAME})
    if(NOT ARG_TIMEOUT)
        set(ARG_TIMEOUT 300)
    endif()
    if(("unit" IN_LIST ARG_LABELS OR "integration" IN_LIST ARG_LABELS) AND NOT "gui" IN_LIST ARG_LABELS)
        add_dependencies(swarm_sanitized_tests ${ARG_NAME})
    endif()
    set_tests_properties(${ARG_NAME} PROPERTIES
        LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
        # No per-user log TOC cache (~/.cache/swarmstation/toc): a test's connect must not depend on
        # what an earlier run left there. Tests of the cache pass their own temporary folder.
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;SWARM_RESOURCE_DIR=${PROJECT_SOURCE_DIR}/resources;SWARMSTATION_TOC_CACHE=off")
endfunction()
