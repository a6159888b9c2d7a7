# Formation shapes, the formation taxonomy of thesis §4.1 (reference generators), the interaction
# graphs of §4.3 and slot assignment. Depends only on util, Eigen and Qt Core.
add_library(swarm_formation STATIC
    ShapeKind.h ShapeKind.cpp
    ShapeLayout.h ShapeLayout.cpp
    Shape.h Shape.cpp
    Yaw.h
    SwarmState.h
    MissionReference.h
    Trajectory.h Trajectory.cpp
    SlotReference.h
    Taxonomy.h Taxonomy.cpp
    ReferenceGenerator.h
    LeaderReferenced.h LeaderReferenced.cpp
    NeighbourReferenced.h NeighbourReferenced.cpp
    FormationLeader.h FormationLeader.cpp
    UnitCentred.h UnitCentred.cpp
    VirtualStructure.h VirtualStructure.cpp
    InteractionGraph.h InteractionGraph.cpp
    AssignmentSolver.h AssignmentSolver.cpp
    SlotAssigner.h SlotAssigner.cpp
    SlotAssignment.h SlotAssignment.cpp
    MemberSpec.h MemberSpec.cpp
    FormationValidator.h FormationValidator.cpp
    FormationSpec.h
    ReferenceGeneratorFactory.h ReferenceGeneratorFactory.cpp)
add_library(swarm::formation ALIAS swarm_formation)
swarm_include_root(swarm_formation formation)
target_link_libraries(swarm_formation
    PUBLIC swarm::util Eigen3::Eigen Qt6::Core
    PRIVATE swarm::compile_options)
