cmake_minimum_required(VERSION 3.25)
project(isph VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ISPH_BUILD_TESTS "Build the test suite" ON)
option(ISPH_NATIVE "Optimise for the build machine (-march=native)" ON)
option(ISPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ISPH_FUZZ "Build the libFuzzer targets (clang; implies the sanitizers)" OFF)

add_compile_options(-Wall -Wextra -Wshadow)
set(ISPH_ARCH_FLAGS)
if(ISPH_NATIVE)
  # AVX-512 is left out: GCC 12 raises false -Wmaybe-uninitialized warnings in its intrinsics
  # under Eigen, and 256-bit vectors are as fast for these memory-bound loops.
  set(ISPH_ARCH_FLAGS -march=native -mno-avx512f)
  add_compile_options(${ISPH_ARCH_FLAGS})
endif()
if(ISPH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ISPH_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ "
                        "-DCMAKE_C_COMPILER=clang, or run scripts/fuzz.sh")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  set(ISPH_SANITIZE ON)
endif()
if(ISPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/isph_dependencies.cmake)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(libgeom)
add_subdirectory(libisph)
add_subdirectory(apps)

# cmake --install: the libraries and their headers as the CMake package isph (isph::geom,
# isph::solver), and the programs.
include(CMakePackageConfigHelpers)
install(EXPORT isphTargets NAMESPACE isph:: DESTINATION lib/cmake/isph)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/isphConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES cmake/isphConfig.cmake cmake/isph_dependencies.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/isphConfigVersion.cmake DESTINATION lib/cmake/isph)

if(ISPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
