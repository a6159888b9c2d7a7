# Run store tests (docs/run-store.md). The crash test kills a helper writer with SIGKILL.
find_package(SQLite3 REQUIRED)

swarm_add_test(NAME tst_runschema SOURCES tst_runschema.cpp RunStoreTestSupport.h
    LIBRARIES swarm::log SQLite::SQLite3 LABELS unit)
swarm_add_test(NAME tst_runstore SOURCES tst_runstore.cpp RunStoreTestSupport.h
    LIBRARIES swarm::log SQLite::SQLite3 LABELS unit)
swarm_add_test(NAME tst_runexport SOURCES tst_runexport.cpp RunStoreTestSupport.h
    LIBRARIES swarm::log SQLite::SQLite3 LABELS unit)
swarm_add_test(NAME tst_runstorefailures SOURCES tst_runstorefailures.cpp RunStoreTestSupport.h
    LIBRARIES swarm::log SQLite::SQLite3 LABELS unit)

add_executable(log_crash_writer CrashWriter.cpp RunStoreTestSupport.h)
target_link_libraries(log_crash_writer PRIVATE swarm::log swarm::compile_options SQLite::SQLite3)
swarm_add_test(NAME tst_runstorecrash SOURCES tst_runstorecrash.cpp RunStoreTestSupport.h
    LIBRARIES swarm::log SQLite::SQLite3 LABELS integration)
target_compile_definitions(tst_runstorecrash PRIVATE SWARM_CRASH_WRITER="$<TARGET_FILE:log_crash_writer>")
add_dependencies(tst_runstorecrash log_crash_writer)
swarm_add_test(NAME tst_formationmetrics SOURCES tst_formationmetrics.cpp RunStoreTestSupport.h
    LIBRARIES swarm::log SQLite::SQLite3 LABELS unit)
swarm_add_test(NAME tst_runstorereadonly SOURCES tst_runstorereadonly.cpp ReadOnlyFolder.h RunStoreTestSupport.h
    LIBRARIES swarm::log SQLite::SQLite3 LABELS unit)
swarm_add_test(NAME tst_studystore SOURCES tst_studystore.cpp RunStoreTestSupport.h
    LIBRARIES swarm::log SQLite::SQLite3 LABELS unit)
swarm_add_test(NAME tst_studymetrics SOURCES tst_studymetrics.cpp RunStoreTestSupport.h
    LIBRARIES swarm::log SQLite::SQLite3 LABELS unit)
