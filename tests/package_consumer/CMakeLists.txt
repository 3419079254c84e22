# A program of a user's own built against the installed isph package (cmake --install): the
# package test of tests/package_test.cmake configures, builds and runs it.
cmake_minimum_required(VERSION 3.25)
project(isph_package_consumer CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(isph 0.1 REQUIRED)
add_executable(hydrostatic_tank hydrostatic_tank.cpp)
target_link_libraries(hydrostatic_tank PRIVATE isph::solver)
