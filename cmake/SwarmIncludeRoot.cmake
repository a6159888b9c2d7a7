# The library order of docs/architecture.md, enforced by the compiler: each library's PUBLIC include
# path is a folder of the build tree that holds only a link to its own source folder
# (build/include/swarm_engine/engine -> core/engine), so "engine/X.h" is found only by the engine
# and by what links it. A lower library that includes a higher one, or a library that includes one
# it does not link, fails with "No such file or directory". Includes keep the "<folder>/X.h" form.
#   swarm_include_root(<target> <folder>)   <folder>: the name the includes use ("engine", "main")
function(swarm_include_root target folder)
    set(root ${CMAKE_BINARY_DIR}/include/${target})
    file(MAKE_DIRECTORY ${root})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${root}/${folder} SYMBOLIC)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "INTERFACE_LIBRARY")
        target_include_directories(${target} INTERFACE ${root})
    else()
        target_include_directories(${target} PUBLIC ${root})
    endif()
endfunction()
