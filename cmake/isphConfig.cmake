# The installed isph package: find_package(isph) gives isph::geom (meshes, seeding; no physics),
# isph::lattice (the particle lattice) and isph::solver (the particles, their models, the time
# loop and LatticeCase), static libraries with their headers, and finds the libraries they link
# (cmake/isph_dependencies.cmake).
include(${CMAKE_CURRENT_LIST_DIR}/isph_dependencies.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/isphTargets.cmake)
