# The formation editor (issue 5): a QPainter canvas with top and side views, the numeric form,
# live validation through core/formation's checks, undo/redo, formation files in the mission
# format.
add_library(swarm_ui_editor STATIC
    EditorLogging.h EditorLogging.cpp
    FormationDraft.h FormationDraft.cpp
    SlotNames.h
    FormationCheck.h FormationCheck.cpp
    FormationFile.h FormationFile.cpp
    DraftCommand.h
    FormationCanvas.h FormationCanvas.cpp
    FormationForm.h FormationForm.cpp
    FormationEditor.h FormationEditor.cpp)
add_library(swarm::ui_editor ALIAS swarm_ui_editor)
swarm_include_root(swarm_ui_editor editor)
target_link_libraries(swarm_ui_editor
    PUBLIC swarm::formation swarm::util Qt6::Widgets Eigen3::Eigen
    PRIVATE swarm::compile_options swarm::mission)
