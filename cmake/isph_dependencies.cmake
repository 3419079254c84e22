# What libgeom and libisph need, found alike by this build and by the installed package's
# isphConfig.cmake (a consumer of the static libraries links their dependencies too).
find_package(OpenMP REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Parallel HDF5 (Debian's OpenMPI build): over several MPI ranks every rank writes its particles
# into the one frame file (docs/parallel.md); one process writes through it as through the serial
# library. Found by its pkg-config module, not FindHDF5: FindHDF5 compiles a C test, which stops
# a consumer project that enables only C++ (and C++ is all a user of the package should need).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ISPH_HDF5 QUIET IMPORTED_TARGET hdf5-openmpi)
if(NOT ISPH_HDF5_FOUND)
  message(FATAL_ERROR "isph needs the parallel (MPI) HDF5 library, pkg-config module hdf5-openmpi: "
                      "install libhdf5-openmpi-dev (isph's scripts/install-deps.sh), then "
                      "configure again in a new build directory")
endif()
find_package(fmt REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(assimp 5.2 REQUIRED)

# SuiteSparse 5.12 (Debian 12) ships neither a CMake config nor a .pc file.
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
set(_ss_libs)
foreach(lib cholmod umfpack amd colamd camd ccolamd suitesparseconfig)
  find_library(SUITESPARSE_${lib}_LIBRARY ${lib} REQUIRED)
  list(APPEND _ss_libs ${SUITESPARSE_${lib}_LIBRARY})
endforeach()
if(NOT TARGET SuiteSparse::SuiteSparse)
  add_library(SuiteSparse::SuiteSparse INTERFACE IMPORTED)
  target_include_directories(SuiteSparse::SuiteSparse INTERFACE ${SUITESPARSE_INCLUDE_DIR})
  target_link_libraries(SuiteSparse::SuiteSparse INTERFACE ${_ss_libs})
endif()

# hypre (CG and BoomerAMG) for the PPE and the implicit viscous solve; Debian's build runs on MPI.
# MPI's C++ component alone: it links libmpi too, and needs no C compiler in a consumer project.
find_package(MPI REQUIRED COMPONENTS CXX)
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY HYPRE REQUIRED)
if(NOT TARGET HYPRE::HYPRE)
  add_library(HYPRE::HYPRE INTERFACE IMPORTED)
  target_include_directories(HYPRE::HYPRE INTERFACE ${HYPRE_INCLUDE_DIR})
  target_link_libraries(HYPRE::HYPRE INTERFACE ${HYPRE_LIBRARY} MPI::MPI_CXX)
endif()

# Zoltan (Debian's Trilinos build) partitions the particles over MPI ranks (libisph/parallel).
find_package(Zoltan CONFIG REQUIRED)
if(NOT TARGET Zoltan::Zoltan)
  add_library(Zoltan::Zoltan INTERFACE IMPORTED)
  target_include_directories(Zoltan::Zoltan INTERFACE ${Zoltan_INCLUDE_DIRS})
  target_link_libraries(Zoltan::Zoltan INTERFACE trilinos_zoltan MPI::MPI_CXX)
endif()

