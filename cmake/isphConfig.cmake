# The installed isph package: find_package(isph) gives isph::geom (meshes, seeding; no physics)
# and isph::solver (the particles, their models and the time loop), static libraries with their
# headers, and finds the libraries they link (cmake/isph_dependencies.cmake).
include(${CMAKE_CURRENT_LIST_DIR}/isph_dependencies.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/isphTargets.cmake)
