# Run reports (docs/reports.md): synthetic runs through the real RunStore, rendered to HTML and
# PDF under the offscreen platform.
swarm_add_test(NAME tst_runreport SOURCES tst_runreport.cpp SyntheticRun.h
    LIBRARIES swarm::report swarm::log Qt6::Widgets LABELS integration)
swarm_add_test(NAME tst_studyreport SOURCES tst_studyreport.cpp SyntheticRun.h
    LIBRARIES swarm::report swarm::log Qt6::Widgets LABELS integration)
