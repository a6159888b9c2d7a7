# The look shared by every view (issue 13, one home): the drone palette, the flight-state colours
# and labels, and the pixel fonts, used by the scene, the live plots, the main window and the
# reports.
add_library(swarm_ui_style STATIC
    DroneStyle.h DroneStyle.cpp)
add_library(swarm::ui_style ALIAS swarm_ui_style)
target_include_directories(swarm_ui_style PUBLIC ${PROJECT_SOURCE_DIR}/ui)
target_link_libraries(swarm_ui_style
    PUBLIC swarm::engine Qt6::Gui
    PRIVATE swarm::compile_options)
