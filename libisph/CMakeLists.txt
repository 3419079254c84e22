add_library(isph_core
  src/bingham.cpp
  src/config.cpp
  src/elastic.cpp
  src/frame_reader.cpp
  src/hypre_amg.cpp
  src/implicit_viscosity.cpp
  src/material_interface.cpp
  src/neighbours.cpp
  src/output.cpp
  src/particle_shifting.cpp
  src/particles.cpp
  src/pressure_poisson.cpp
  src/profiles.cpp
  src/rigid.cpp
  src/contact.cpp
  src/simulation.cpp
  src/state_archive.cpp
  src/suspension.cpp
  src/viscosity.cpp)
target_include_directories(isph_core PUBLIC include)
target_link_libraries(isph_core
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX fmt::fmt
  PRIVATE HDF5::HDF5 SuiteSparse::SuiteSparse HYPRE::HYPRE)
