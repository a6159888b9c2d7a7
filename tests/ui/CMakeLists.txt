# The main window driven through its real widgets (objectName), offscreen, on the real-time
# simulated swarm: flights take the seconds they take, so these are the slow GUI tests.
swarm_add_test(NAME tst_mainwindow SOURCES tst_mainwindow.cpp Station.h LayoutCheck.h
    LIBRARIES swarm::ui_main swarm::ui_scene swarm::ui_plots swarm::ui_editor swarm::ui_settings swarm::ui_runs swarm::log
    swarm_mocap_fake_server Qt6::Widgets LABELS gui TIMEOUT 300)
swarm_add_test(NAME tst_flightpreconditions SOURCES tst_flightpreconditions.cpp
    LIBRARIES swarm::ui_main LABELS unit gui)
# The emergency stop's lock, the pre-flight checklist, authorise, restart and the abort
# levels, judged on the simulated world's true heights and motor commands (Station.h).
swarm_add_test(NAME tst_preflightrecovery SOURCES tst_preflightrecovery.cpp Station.h
    LIBRARIES swarm::ui_main swarm::session Qt6::Widgets LABELS gui TIMEOUT 300)
# "converging" -> "in formation" against the simulated world's truth, on virtual time.
swarm_add_test(NAME tst_formationconvergence SOURCES tst_formationconvergence.cpp ../engine/EngineRig.h
    LIBRARIES swarm::ui_main swarm::engine swarm::sim LABELS integration)
# The status line and the converging state through the real window, on the real-time swarm.
swarm_add_test(NAME tst_swarmhealth SOURCES tst_swarmhealth.cpp Station.h
    LIBRARIES swarm::ui_main swarm::session Qt6::Widgets LABELS gui TIMEOUT 120)
