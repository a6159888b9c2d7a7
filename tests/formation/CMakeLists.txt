# core/formation: shapes, taxonomy generators, interaction graphs, validation, slot assignment.
foreach(unit shape taxonomy graph validation assignment)
    swarm_add_test(NAME tst_formation_${unit}
        SOURCES tst_formation_${unit}.cpp FormationTestSupport.h
        LIBRARIES swarm::formation
        LABELS unit)
endforeach()
