# swarmstation-bench: benchmarks with JSON output (docs/benchmarks.md). Its timings judge nothing in ctest;
# the smoke runs below (label bench) only check that each benchmark still produces its JSON.
add_executable(swarmstation-bench main.cpp BenchSim.h BenchSim.cpp BenchMpc.h BenchMpc.cpp
    BenchDecentralizedMpc.h BenchDecentralizedMpc.cpp BenchEngine.h BenchEngine.cpp
    BenchConnect.h BenchConnect.cpp BenchSoak.h BenchSoak.cpp BenchLog.h BenchLog.cpp)
target_link_libraries(swarmstation-bench PRIVATE swarm::sim swarm::engine swarm::control swarm::log swarm::session
    Qt6::Core swarm::compile_options)

# A smoke run keeps the tool working; it asserts the JSON is produced, not a timing.
add_test(NAME bench_sim_smoke COMMAND swarmstation-bench sim --drones 2 --seconds 1 --json)
set_tests_properties(bench_sim_smoke PROPERTIES LABELS bench PASS_REGULAR_EXPRESSION "\"realtime_factor\":")
add_test(NAME bench_mpc_smoke COMMAND swarmstation-bench mpc --drones 4 --horizon 10 --kmax 3 --updates 50 --json)
set_tests_properties(bench_mpc_smoke PROPERTIES LABELS bench PASS_REGULAR_EXPRESSION "\"median_us\":")
add_test(NAME bench_decentralized_mpc_smoke COMMAND swarmstation-bench mpc --controller decentralized_mpc --horizon 10 --kmax 3 --updates 20 --json)
set_tests_properties(bench_decentralized_mpc_smoke PROPERTIES LABELS bench PASS_REGULAR_EXPRESSION "\"tick_median_us_50_drones\":")
add_test(NAME bench_log_smoke COMMAND swarmstation-bench log --rows 20000 --db ${CMAKE_CURRENT_BINARY_DIR}/bench-log.db --json)
set_tests_properties(bench_log_smoke PROPERTIES LABELS bench PASS_REGULAR_EXPRESSION "\"rows_per_second\":")
add_test(NAME bench_store_smoke COMMAND swarmstation-bench store --repeats 2 --json)
set_tests_properties(bench_store_smoke PROPERTIES LABELS bench PASS_REGULAR_EXPRESSION "\"visible_after_max_ms\":")
# The whole default mission on virtual time (about 1 s), and a short one paced by the wall clock
# (about 29 s: the figure-eight cut to 1 s; every other phase as in the default mission).
add_test(NAME bench_engine_smoke COMMAND swarmstation-bench engine --json)
set_tests_properties(bench_engine_smoke PROPERTIES LABELS bench PASS_REGULAR_EXPRESSION "\"realtime_factor\":")
add_test(NAME bench_engine_realtime_smoke COMMAND swarmstation-bench engine --realtime --seconds 1 --json)
set_tests_properties(bench_engine_realtime_smoke PROPERTIES LABELS bench TIMEOUT 120
    PASS_REGULAR_EXPRESSION "\"period_deviation_p99_ms\":")
add_test(NAME bench_connect_smoke COMMAND swarmstation-bench connect --drones 1,2 --json)
set_tests_properties(bench_connect_smoke PROPERTIES LABELS bench PASS_REGULAR_EXPRESSION "\"toc_item_requests\":0")
# Two minutes of the soak (the hour takes about 80 s, too long for every test run: docs/benchmarks.md).
add_test(NAME bench_soak_smoke COMMAND swarmstation-bench soak --minutes 2 --json)
set_tests_properties(bench_soak_smoke PROPERTIES LABELS bench PASS_REGULAR_EXPRESSION "\"non_finite_commands\":0")
# The engine benches connect through the engine, which uses the per-user log TOC cache: keep the
# smoke runs off ~/.cache, as swarm_add_test does for the tests.
set_tests_properties(bench_engine_smoke bench_engine_realtime_smoke bench_soak_smoke PROPERTIES ENVIRONMENT "SWARMSTATION_TOC_CACHE=off")
