# A project outside the gr1x tree that uses the installed package.
cmake_minimum_required(VERSION 3.25)
project(gr1x_consumer LANGUAGES CXX)
find_package(gr1x 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE gr1x::gr1x)
