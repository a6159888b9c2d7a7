# Run reports (docs/reports.md): one run, a comparison or a study, HTML or PDF, figures drawn offscreen
# with QCustomPlot. Qt Widgets lives here, never in core/.
add_library(swarm_report STATIC
    Report.h Report.cpp
    ReportLogging.h ReportLogging.cpp
    RunParameters.h RunParameters.cpp
    RunData.h RunData.cpp
    Statistics.h Statistics.cpp
    RadioDelay.h RadioDelay.cpp
    RestNoise.h RestNoise.cpp
    Deviation.h Deviation.cpp
    ReportStyle.h ReportStyle.cpp
    ReportPlot.h ReportPlot.cpp
    Figure.h Figures.h
    HistogramFigure.cpp
    ControlFigures.cpp
    DeviationFigures.cpp
    OperationsFigures.cpp
    Html.h Html.cpp
    ReportSection.h
    RunSections.h RunSections.cpp
    SummarySection.cpp
    SensingSections.cpp
    ControlSections.cpp
    FormationSections.cpp
    TimingSection.cpp
    OperationsSection.cpp
    CompareSections.cpp
    StudyReport.h StudyReport.cpp
    StudySections.h StudySections.cpp
    StudyFigures.cpp
    ReportDocument.h ReportDocument.cpp
    ReportWriter.h ReportWriter.cpp)
add_library(swarm::report ALIAS swarm_report)
swarm_include_root(swarm_report report)
target_link_libraries(swarm_report
    PUBLIC swarm::log swarm::util Qt6::Core
    PRIVATE swarm::ui_style
    PRIVATE swarm::compile_options Qt6::Gui Qt6::Widgets Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
