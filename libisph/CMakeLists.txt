add_library(isph_core
  src/bodies/contact.cpp
  src/bodies/coupling.cpp
  src/bodies/prescribed_bodies.cpp
  src/bodies/rigid.cpp
  src/core/config.cpp
  src/core/ranks.cpp
  src/core/settings.cpp
  src/core/seeding.cpp
  src/core/lattice_case.cpp
  src/core/material_interface.cpp
  src/core/neighbours.cpp
  src/core/particles.cpp
  src/core/prescribed_motion.cpp
  src/core/state_archive.cpp
  src/io/frame_reader.cpp
  src/io/output.cpp
  src/io/probes.cpp
  src/io/pressure_history.cpp
  src/io/profiles.cpp
  src/linear/amg_cg_solver.cpp
  src/linear/distributed_amg_cg.cpp
  src/linear/hypre_amg.cpp
  src/linear/sparse_solver.cpp
  src/pressure/pressure_poisson.cpp
  src/pressure/wall_condition.cpp
  src/parallel/decomposition.cpp
  src/parallel/distributed_particles.cpp
  src/scheme/particle_shifting.cpp
  src/scheme/simulation.cpp
  src/scheme/time_loop.cpp
  src/soil/bingham.cpp
  src/soil/elastic.cpp
  src/soil/suspension.cpp
  src/viscosity/implicit_viscosity.cpp
  src/viscosity/viscosity.cpp
  src/waves/damping_zone.cpp
  src/waves/wave_theory.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
target_include_directories(isph_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:include>
                                     PRIVATE src)
# version.cpp: the version and the git revision, written at every build (only when they change).
add_custom_target(isph_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/version.cpp -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
  COMMENT "isph version and git revision")
add_dependencies(isph_core isph_version)
target_link_libraries(isph_core
  PUBLIC isph_lattice Eigen3::Eigen OpenMP::OpenMP_CXX fmt::fmt MPI::MPI_CXX
  PRIVATE PkgConfig::ISPH_HDF5 SuiteSparse::SuiteSparse HYPRE::HYPRE Zoltan::Zoltan)
# Installed as isph::solver (the top-level CMakeLists.txt, "cmake --install").
# A program built on the installed library compiles its headers (Eigen's types) for the same
# instructions, or their alignment would not agree.
target_compile_options(isph_core INTERFACE "$<INSTALL_INTERFACE:${ISPH_ARCH_FLAGS}>")
set_target_properties(isph_core PROPERTIES EXPORT_NAME solver)
install(TARGETS isph_core EXPORT isphTargets ARCHIVE DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
