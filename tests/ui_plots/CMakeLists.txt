# The scene view and the live plots (issue 5), driven with synthetic snapshots under the
# offscreen platform; swarmstation-plotbench times the plots' replot (docs/benchmarks.md).
swarm_add_test(NAME tst_sceneview SOURCES tst_sceneview.cpp SyntheticSwarm.h
    LIBRARIES swarm::ui_scene LABELS gui)
swarm_add_test(NAME tst_liveplots SOURCES tst_liveplots.cpp SyntheticSwarm.h
    LIBRARIES swarm::ui_plots swarm::ui_scene LABELS gui)

# swarmstation-plotbench: the live plots' frame rate (docs/benchmarks.md); the smoke test only
# checks that it runs and reports, never a timing.
add_executable(swarmstation-plotbench bench_liveplots.cpp SyntheticSwarm.h)
target_link_libraries(swarmstation-plotbench PRIVATE swarm::ui_plots Qt6::Widgets swarm::compile_options)
add_test(NAME bench_plots_smoke COMMAND swarmstation-plotbench --seconds 5 --frames 20)
set_tests_properties(bench_plots_smoke PROPERTIES LABELS bench PASS_REGULAR_EXPRESSION "\"fps_median\":"
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
