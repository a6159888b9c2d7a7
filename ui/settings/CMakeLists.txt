# The controller settings dialog (issue 5): every MPC parameter with its unit, range and thesis
# name, checked by the mission validator as it is typed.
add_library(swarm_ui_settings STATIC
    SettingsLogging.h SettingsLogging.cpp
    ControllerFields.h ControllerFields.cpp
    ControllerSettingsDialog.h ControllerSettingsDialog.cpp)
add_library(swarm::ui_settings ALIAS swarm_ui_settings)
swarm_include_root(swarm_ui_settings settings)
target_link_libraries(swarm_ui_settings
    PUBLIC swarm::mission swarm::formation swarm::util Qt6::Widgets
    PRIVATE swarm::compile_options)
