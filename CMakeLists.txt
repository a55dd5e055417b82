cmake_minimum_required(VERSION 3.25)
project(gr1x VERSION 0.1.0 DESCRIPTION "Explicit-state GR(1) synthesis and specification diagnosis" LANGUAGES CXX)

option(GR1X_BUILD_TOOLS "Build the gr1x command-line tool" ${PROJECT_IS_TOP_LEVEL})
option(GR1X_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(GR1X_BUILD_BENCH "Build the benchmark runners" ${PROJECT_IS_TOP_LEVEL})
option(GR1X_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GR1X_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Boost 1.74 REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Warnings and sanitizers apply to everything built here, never to consumers.
add_library(gr1x_build_flags INTERFACE)
# GCC 12 warns about members left to their defaults in designated initializers, which is the
# point of them here; later GCCs no longer do.
target_compile_options(gr1x_build_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                                                  -Wno-missing-field-initializers
                                                  $<$<BOOL:${GR1X_WARNINGS_AS_ERRORS}>:-Werror>)
if(GR1X_SANITIZE)
  target_compile_options(gr1x_build_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                    -fno-sanitize-recover=undefined)
  target_link_options(gr1x_build_flags INTERFACE -fsanitize=address,undefined)
endif()

add_library(gr1x_lib
  src/core/arena.cpp
  src/spec/expr.cpp
  src/spec/spec.cpp
  src/parse/parse.cpp
  src/parse/line_reader.cpp
  src/parse/slugsin.cpp
  src/parse/structuredslugs.cpp
  src/parse/spc.cpp
  src/ltlmop/sectioned_text.cpp
  src/ltlmop/workspace.cpp
  src/ltlmop/geometry.cpp
  src/ltlmop/structured_english.cpp
  src/ltlmop/jtlv_ltl.cpp
  src/ltlmop/ltlmop_spec.cpp
  src/compile/program.cpp
  src/compile/enumerator.cpp
  src/compile/compiled_spec.cpp
  src/compile/compile.cpp
  src/compile/stepper.cpp
  src/compile/successors.cpp
  src/game/game.cpp
  src/solve/attractor.cpp
  src/solve/solve.cpp
  src/solve/on_the_fly.cpp
  src/strategy/strategy.cpp
  src/strategy/strategy_io.cpp
  src/verify/verify.cpp
  src/convert/spec_writer.cpp
  src/convert/spc_writer.cpp
  src/analyze/analyze.cpp
  src/analyze/core.cpp
  src/analyze/explain.cpp
  src/generate/families.cpp
  src/play/play.cpp
)
add_library(gr1x::gr1x ALIAS gr1x_lib)
target_compile_features(gr1x_lib PUBLIC cxx_std_20)
target_include_directories(gr1x_lib
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
# nlohmann_json is header-only and used only inside the library, so consumers need not find it.
target_link_libraries(gr1x_lib PUBLIC Boost::boost TBB::tbb
                               PRIVATE $<BUILD_INTERFACE:gr1x_build_flags> $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
                                       $<BUILD_INTERFACE:Eigen3::Eigen>)
target_sources(gr1x_lib PUBLIC FILE_SET HEADERS BASE_DIRS include FILES
  include/gr1x/gr1x.hpp
  include/gr1x/error.hpp
  include/gr1x/diagnostic.hpp
  include/gr1x/expr.hpp
  include/gr1x/spec.hpp
  include/gr1x/parse.hpp
  include/gr1x/state_set.hpp
  include/gr1x/game.hpp
  include/gr1x/compile.hpp
  include/gr1x/stepper.hpp
  include/gr1x/solve.hpp
  include/gr1x/on_the_fly.hpp
  include/gr1x/strategy.hpp
  include/gr1x/strategy_io.hpp
  include/gr1x/verify.hpp
  include/gr1x/workspace.hpp
  include/gr1x/spec_writer.hpp
  include/gr1x/analyze.hpp
  include/gr1x/generate.hpp
  include/gr1x/play.hpp
)
# The library is gr1x::gr1x (libgr1x); the plain name `gr1x` is the command-line tool.
set_target_properties(gr1x_lib PROPERTIES OUTPUT_NAME gr1x EXPORT_NAME gr1x VERSION ${PROJECT_VERSION}
                                          SOVERSION ${PROJECT_VERSION_MAJOR})

if(GR1X_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(GR1X_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GR1X_BUILD_BENCH)
  add_subdirectory(bench)
endif()

install(TARGETS gr1x_lib EXPORT gr1x-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT gr1x-targets NAMESPACE gr1x:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gr1x)
configure_package_config_file(cmake/gr1x-config.cmake.in ${PROJECT_BINARY_DIR}/gr1x-config.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gr1x)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/gr1x-config-version.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/gr1x-config.cmake ${PROJECT_BINARY_DIR}/gr1x-config-version.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gr1x)
