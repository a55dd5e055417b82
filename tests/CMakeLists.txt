find_package(Catch2 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(httplib REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(Threads REQUIRED)
include(Catch)

# Tests that read the shared corpus look for it beside the checkout and skip when it is absent.
get_filename_component(GR1X_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)

add_executable(gr1x_tests
  main.cpp
  support/reference_solver.cpp
  support/random_spec.cpp
  support/cooperative_run.cpp
  unit/expr_test.cpp
  unit/parse_slugsin_test.cpp
  unit/parse_structuredslugs_test.cpp
  unit/program_test.cpp
  unit/words_by_ids_test.cpp
  unit/id_by_key_test.cpp
  unit/chunked_vector_test.cpp
  unit/state_set_test.cpp
  unit/game_test.cpp
  unit/compile_test.cpp
  unit/solve_test.cpp
  unit/random_differential_test.cpp
  unit/on_the_fly_test.cpp
  unit/strategy_test.cpp
  unit/workspace_test.cpp
  unit/structured_english_test.cpp
  unit/ltlmop_test.cpp
  unit/spec_writer_test.cpp
  unit/spc_test.cpp
  unit/generate_test.cpp
  unit/analyze_test.cpp
  unit/core_explain_test.cpp
  unit/corpus_test.cpp
  unit/mutated_specs_test.cpp
  unit/play_test.cpp
  cli/cli_test.cpp
  cli/machines_cli_test.cpp
  cli/play_cli_test.cpp
)
target_include_directories(gr1x_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gr1x_tests PRIVATE gr1x::gr1x Catch2::Catch2 nlohmann_json::nlohmann_json PkgConfig::httplib Threads::Threads
                                         gr1x_build_flags)
target_compile_definitions(gr1x_tests PRIVATE
  GR1X_SHARED_DIR="${GR1X_SHARED_DIR}"
  GR1X_SPECS_DIR="${PROJECT_SOURCE_DIR}/specs"
  GR1X_CLI="$<TARGET_FILE:gr1x>")
add_dependencies(gr1x_tests gr1x)
catch_discover_tests(gr1x_tests PROPERTIES TIMEOUT 900)

# The browser game, end to end: Debian's Chromium driven by playwright-core (npm ci in
# tests/browser installs it from the lock file; it downloads no browser). Skips (77) when either
# is missing; screenshots of each step land in the build folder.
find_program(GR1X_NODE node)
if(GR1X_NODE)
  add_test(NAME browser_play
           COMMAND ${GR1X_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/play_test.mjs $<TARGET_FILE:gr1x>
                   ${PROJECT_SOURCE_DIR}/specs/paper/listing2_unrealizable.spec
                   ${PROJECT_SOURCE_DIR}/specs/slugs/delivery.structuredslugs ${CMAKE_BINARY_DIR}/screenshots)
  set_tests_properties(browser_play PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# The side-by-side runner (bench/side_by_side.py) with stand-ins for slugs; skips without python3.
find_program(GR1X_PYTHON3 python3)
if(GR1X_PYTHON3)
  add_test(NAME side_by_side_runner
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bench/side_by_side_test.sh ${GR1X_PYTHON3} $<TARGET_FILE:gr1x>
                   ${CMAKE_CURRENT_BINARY_DIR}/side_by_side_work)
  set_tests_properties(side_by_side_runner PROPERTIES TIMEOUT 300)
endif()

# The installed library carries sanitizer instrumentation that a plain consumer cannot link.
if(NOT GR1X_SANITIZE)
  add_subdirectory(package)
endif()
add_subdirectory(headers)
