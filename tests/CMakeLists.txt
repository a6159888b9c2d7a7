# One Qt Test executable per unit, mirroring core/; labels: unit, integration, gui, bench, hardware.
add_subdirectory(vehicle)
add_subdirectory(formation)
add_subdirectory(control)
add_subdirectory(radio)
add_subdirectory(sim)
add_subdirectory(engine)
add_subdirectory(bench)
