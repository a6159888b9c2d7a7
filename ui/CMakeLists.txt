# Qt Widgets code (design.md, Layers): reports now; the main window, panels and plots later.
add_subdirectory(style)
add_subdirectory(report)
add_subdirectory(scene)
add_subdirectory(editor)
add_subdirectory(main)
add_subdirectory(plots)
add_subdirectory(settings)
add_subdirectory(runs)
