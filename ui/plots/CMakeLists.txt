# The live plots of the main window (issue 5, "Live plots"): QCustomPlot time series of the
# engine's snapshots. The drone colours come from the ui/style's DroneStyle, so a drone looks the
# same in both.
add_library(swarm_ui_plots STATIC
    PlotSeries.h PlotSeries.cpp
    LegendLineItem.h LegendLineItem.cpp
    SeriesPanel.h SeriesPanel.cpp
    PlotControls.h PlotControls.cpp
    LivePlots.h LivePlots.cpp)
add_library(swarm::ui_plots ALIAS swarm_ui_plots)
swarm_include_root(swarm_ui_plots plots)
target_link_libraries(swarm_ui_plots
    PUBLIC swarm::engine swarm::util Qt6::Widgets Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6
    PRIVATE swarm::ui_scene swarm::ui_style swarm::compile_options)
