# The live scene of the main window (issue 5, "Scene view"): top and side views of the swarm
# drawn with QCustomPlot, in the colours of ui/style.
add_library(swarm_ui_scene STATIC
    TrailBuffer.h TrailBuffer.cpp
    SceneModel.h SceneModel.cpp
    ScenePlane.h
    SceneViewport.h SceneViewport.cpp
    LabelPlacer.h LabelPlacer.cpp
    SceneLabels.h SceneLabels.cpp
    SceneProjection.h SceneProjection.cpp
    SceneLegend.h SceneLegend.cpp
    SceneLayout.h SceneLayout.cpp
    SceneNavigator.h SceneNavigator.cpp
    SceneView.h SceneView.cpp)
add_library(swarm::ui_scene ALIAS swarm_ui_scene)
swarm_include_root(swarm_ui_scene scene)
target_link_libraries(swarm_ui_scene
    PUBLIC swarm::engine swarm::formation swarm::ui_style Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6
    PRIVATE swarm::compile_options)
