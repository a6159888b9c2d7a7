# One static library per folder; the order below is the dependency order (docs/architecture.md).
# core has no QObject classes: skip moc scanning.
set(CMAKE_AUTOMOC OFF)
add_subdirectory(util)
add_subdirectory(vehicle)
add_subdirectory(formation)
add_subdirectory(control)
add_subdirectory(radio)
add_subdirectory(mocap)
add_subdirectory(sim)
add_subdirectory(engine)
add_subdirectory(log)
add_subdirectory(mission)
add_subdirectory(session)
