# Qt Widgets code, above core/ (docs/architecture.md, Libraries and their order): reports, the 3D scene,
# the drone palette and fonts they share (style),
# the formation editor, the main window and its panels, live plots, settings dialogs and the run browser.
add_subdirectory(style)
add_subdirectory(report)
add_subdirectory(scene)
add_subdirectory(editor)
add_subdirectory(main)
add_subdirectory(plots)
add_subdirectory(settings)
add_subdirectory(runs)
