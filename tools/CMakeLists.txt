find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(gr1x
  gr1x/main.cpp
  gr1x/common.cpp
  gr1x/check.cpp
  gr1x/machines.cpp
  gr1x/convert.cpp
  gr1x/analyze.cpp
  gr1x/generate.cpp
)
target_link_libraries(gr1x PRIVATE gr1x::gr1x CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json gr1x_build_flags)
install(TARGETS gr1x RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
