# The controller comparison study (docs/study.md): its cells planned from the options, the missions
# resized to each drone count, the study's faults, and the runner flying the cells in parallel
# simulated sessions into one run store. Above session in the library order.
add_library(swarm_study STATIC
    MissionResizer.h MissionResizer.cpp
    StudyFaults.h StudyFaults.cpp
    StudyPlan.h StudyPlan.cpp
    StudyRunner.h StudyRunner.cpp)
add_library(swarm::study ALIAS swarm_study)
swarm_include_root(swarm_study study)
target_link_libraries(swarm_study
    PUBLIC swarm::session swarm::mission swarm::log
    PRIVATE swarm::compile_options)
