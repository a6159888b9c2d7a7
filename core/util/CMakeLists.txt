# Header-only vocabulary shared by every core library (error values, a fixed-capacity queue, folder
# access, the run clock).
add_library(swarm_util INTERFACE Result.h BoundedQueue.h FolderAccess.h Clock.h)
add_library(swarm::util ALIAS swarm_util)
swarm_include_root(swarm_util util)
target_link_libraries(swarm_util INTERFACE Qt6::Core)
