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
if(ISPH_NATIVE)
  # AVX-512 is left out: GCC 12 raises false -Wmaybe-uninitialized warnings in its intrinsics
  # under Eigen, and 256-bit vectors are as fast for these memory-bound loops.
  add_compile_options(-march=native -mno-avx512f)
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

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Parallel HDF5 (Debian's OpenMPI build): over several MPI ranks every rank writes its particles
# into the one particles.h5 (docs/parallel.md); one process writes through it as through the
# serial library.
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "isph needs the parallel (MPI) HDF5 library: install libhdf5-openmpi-dev "
                      "(scripts/install-deps.sh), then configure again in a new build directory")
endif()
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(assimp 5.2 REQUIRED)

# SuiteSparse 5.12 ships neither a CMake config nor a .pc file (see shared toolchain notes).
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
set(_ss_libs)
foreach(lib cholmod umfpack amd colamd camd ccolamd suitesparseconfig)
  find_library(SUITESPARSE_${lib}_LIBRARY ${lib} REQUIRED)
  list(APPEND _ss_libs ${SUITESPARSE_${lib}_LIBRARY})
endforeach()
add_library(SuiteSparse::SuiteSparse INTERFACE IMPORTED)
target_include_directories(SuiteSparse::SuiteSparse INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(SuiteSparse::SuiteSparse INTERFACE ${_ss_libs})

# hypre (BoomerAMG) for the PPE; Debian's build runs on MPI, used here as one process.
find_package(MPI REQUIRED COMPONENTS C CXX)
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY HYPRE REQUIRED)
add_library(HYPRE::HYPRE INTERFACE IMPORTED)
target_include_directories(HYPRE::HYPRE INTERFACE ${HYPRE_INCLUDE_DIR})
target_link_libraries(HYPRE::HYPRE INTERFACE ${HYPRE_LIBRARY} MPI::MPI_CXX MPI::MPI_C)

# Zoltan (Debian's Trilinos build) partitions the particles over MPI ranks (libisph/parallel).
find_package(Zoltan CONFIG REQUIRED)
add_library(Zoltan::Zoltan INTERFACE IMPORTED)
target_include_directories(Zoltan::Zoltan INTERFACE ${Zoltan_INCLUDE_DIRS})
target_link_libraries(Zoltan::Zoltan INTERFACE trilinos_zoltan MPI::MPI_C)

add_subdirectory(libgeom)
add_subdirectory(libisph)
add_subdirectory(apps)

if(ISPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
