# Mission files: the JSON schema of docs/missions.md, parsing with errors that name the file and
# field, validation (core/formation's validators for the formations), canonical writing, and the
# import of Crazyswarm2 swarm files (the project's only YAML, through yaml-cpp).
find_package(yaml-cpp REQUIRED)
add_library(swarm_mission STATIC
    JsonReader.h JsonReader.cpp
    DroneEntry.h FaultEntry.h SimulationEntry.h ControllerSettings.h Phase.h
    MissionNames.h MissionNames.cpp
    MissionReader.h MissionReader.cpp
    MissionValidator.h MissionValidator.cpp
    MissionWriter.h MissionWriter.cpp
    CrazyswarmImport.h CrazyswarmImport.cpp
    StudyScaling.h
    Mission.h Mission.cpp)
add_library(swarm::mission ALIAS swarm_mission)
swarm_include_root(swarm_mission mission)
target_link_libraries(swarm_mission
    PUBLIC swarm::util swarm::vehicle swarm::formation swarm::control swarm::radio swarm::engine Qt6::Core
    PRIVATE swarm::compile_options yaml-cpp)
# Its own translation unit: yaml-cpp's headers stay out of the other files, and its file-scope
# helpers (describe, joinPath, Importer) cannot clash with theirs in a unity build.
set_source_files_properties(CrazyswarmImport.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
