find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(httplib REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(Threads REQUIRED)

# The page of `gr1x serve` becomes a string in a generated header (reconfigured when it changes).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gr1x/page/play.html)
file(READ gr1x/page/play.html GR1X_PLAY_PAGE)
configure_file(gr1x/play_page.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/play_page.hpp @ONLY)

# What gr1x and gr1x-serve share.
add_library(gr1x_cli_common STATIC gr1x/common.cpp gr1x/sentences.cpp gr1x/play_view.cpp gr1x/serve_command.cpp)
target_link_libraries(gr1x_cli_common PUBLIC gr1x::gr1x CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
                                      PRIVATE gr1x_build_flags)

add_executable(gr1x
  gr1x/main.cpp
  gr1x/check.cpp
  gr1x/machines.cpp
  gr1x/convert.cpp
  gr1x/analyze.cpp
  gr1x/generate.cpp
  gr1x/play.cpp
  gr1x/allocator.cpp
)
target_link_libraries(gr1x PRIVATE gr1x_cli_common gr1x_build_flags)

# `gr1x serve` runs this helper, which alone links cpp-httplib: loading it (and OpenSSL through
# it) would add about 2 ms to the start of every other gr1x command.
add_executable(gr1x-serve gr1x/serve_main.cpp gr1x/serve.cpp gr1x/allocator.cpp)
target_include_directories(gr1x-serve PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(gr1x-serve PRIVATE gr1x_cli_common PkgConfig::httplib Threads::Threads gr1x_build_flags)
add_dependencies(gr1x gr1x-serve)
install(TARGETS gr1x gr1x-serve RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
