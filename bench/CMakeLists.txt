# Benchmark runners (not tests): built when GR1X_BUILD_BENCH is ON. See bench/README.md.
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# gr1x_bench: runs `gr1x check --json` on every spec of a corpus as a child process and
# tabulates sizes, times and peak memory (optionally against slugs' EXPECTED.md).
add_executable(gr1x_bench gr1x_bench.cpp)
target_compile_features(gr1x_bench PRIVATE cxx_std_20)
target_link_libraries(gr1x_bench PRIVATE CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json gr1x_build_flags)
if(TARGET gr1x)
  # Default --gr1x: the command-line tool of this build tree.
  target_compile_definitions(gr1x_bench PRIVATE GR1X_BENCH_DEFAULT_GR1X="$<TARGET_FILE:gr1x>")
  add_dependencies(gr1x_bench gr1x)
endif()

# attractor_bench: the solver alone on large synthetic games built through gr1x::game_parts.
add_executable(attractor_bench attractor_bench.cpp)
target_link_libraries(attractor_bench PRIVATE gr1x::gr1x CLI11::CLI11 fmt::fmt TBB::tbb gr1x_build_flags)

# machine_bench: strategy / counterstrategy extraction time and size against game size.
add_executable(machine_bench machine_bench.cpp)
target_link_libraries(machine_bench PRIVATE gr1x::gr1x CLI11::CLI11 fmt::fmt gr1x_build_flags)

# analyze_bench: diagnosis time (findings, cores, explanations) per spec.
add_executable(analyze_bench analyze_bench.cpp)
target_link_libraries(analyze_bench PRIVATE gr1x::gr1x CLI11::CLI11 fmt::fmt gr1x_build_flags)

# The runner itself, on the bundled slugs specs: three runs each, every verdict decided.
if(GR1X_BUILD_TESTS AND TARGET gr1x)
  add_test(NAME gr1x_bench_runs COMMAND gr1x_bench --runs 3 ${PROJECT_SOURCE_DIR}/specs/slugs)
  set_tests_properties(gr1x_bench_runs PROPERTIES
    PASS_REGULAR_EXPRESSION "3 runs each \\(the row of median wall time\\).*2 specs: 2 realizable, 0 unrealizable, 0 limit, 0 timeout, 0 error")
endif()
