cmake_minimum_required(VERSION 3.25)
project(SwarmStation
    VERSION 0.1.0
    DESCRIPTION "Ground station for formation flight of Crazyflie swarms under centralized MPC"
    HOMEPAGE_URL "https://example.invalid/swarmstation"
    LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SWARM_BUILD_TESTS "Build the Qt Test executables and benchmarks" ON)
option(SWARM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Network Test Widgets PrintSupport)
find_package(QCustomPlotQt6 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED) # the decentralized MPC's worker pool (core/control/WorkerPool)
qt_standard_project_setup()

include(cmake/SwarmCompileOptions.cmake)
include(cmake/SwarmIncludeRoot.cmake)
if(SWARM_BUILD_TESTS)
    enable_testing()
endif()

add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)

install(DIRECTORY resources/vehicles DESTINATION share/swarmstation)

if(SWARM_BUILD_TESTS)
    add_subdirectory(tests)
endif()

add_subdirectory(installer)
