# The main window (issue 5): the session the GUI flies, and the widgets around it. The views of
# the other ui/ parts (scene, plots, editor, settings, runs) are placed in its workspace.
add_library(swarm_ui_main STATIC
    UiLogging.h UiLogging.cpp
    SessionController.h SessionController.cpp
    FlightStateStyle.h FlightStateStyle.cpp
    FlightPreconditions.h FlightPreconditions.cpp
    FormationMoves.h FormationMoves.cpp
    JogKeys.h JogKeys.cpp
    FlightActions.h FlightActions.cpp
    FlightControls.h FlightControls.cpp
    PreflightChecklist.h PreflightChecklist.cpp
    SortieWatch.h SortieWatch.cpp
    SortieReport.h SortieReport.cpp
    StopKeys.h StopKeys.cpp
    EmergencyStopButton.h EmergencyStopButton.cpp
    FormationConvergence.h FormationConvergence.cpp
    BatteryHealth.h BatteryHealth.cpp
    SwarmTableModel.h SwarmTableModel.cpp
    SwarmStatusLine.h SwarmStatusLine.cpp LoopRate.h
    SwarmPanel.h SwarmPanel.cpp
    EventLogModel.h EventLogModel.cpp
    EventLogView.h EventLogView.cpp
    ConnectionStrip.h ConnectionStrip.cpp
    MocapServerPanel.h MocapServerPanel.cpp
    RadioScanPanel.h RadioScanPanel.cpp
    HardwareSettings.h HardwareSettings.cpp
    HardwareSetupDialog.h HardwareSetupDialog.cpp
    Workspace.h Workspace.cpp
    WindowSettings.h WindowSettings.cpp
    MainWindow.h MainWindow.cpp MainWindowMenus.cpp)
add_library(swarm::ui_main ALIAS swarm_ui_main)
swarm_include_root(swarm_ui_main main)
target_link_libraries(swarm_ui_main
    PUBLIC swarm::session swarm::engine swarm::mission swarm::mocap Qt6::Widgets
    PRIVATE swarm::crazyradio
    PRIVATE swarm::ui_style swarm::ui_scene swarm::ui_plots swarm::ui_editor swarm::ui_settings swarm::ui_runs swarm::log
    PRIVATE swarm::compile_options)
