# Header-only vocabulary shared by every core library (error values, a fixed-capacity queue, folder
# access, the run clock).
add_library(swarm_util INTERFACE)
add_library(swarm::util ALIAS swarm_util)
target_sources(swarm_util INTERFACE FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}/core FILES Result.h BoundedQueue.h FolderAccess.h Clock.h)
target_include_directories(swarm_util INTERFACE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(swarm_util INTERFACE Qt6::Core)
