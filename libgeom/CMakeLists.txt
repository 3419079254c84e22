add_library(isph_geom src/lattice.cpp src/mesh_io.cpp src/mass_properties.cpp src/mesh_check.cpp src/mesh_seed.cpp src/mesh_ply.cpp src/wall_coverage.cpp)
target_include_directories(isph_geom PUBLIC include)
target_link_libraries(isph_geom PRIVATE CGAL::CGAL assimp::assimp fmt::fmt OpenMP::OpenMP_CXX)
# GCC 12 reports a false -Wmaybe-uninitialized deep inside Boost.Graph's adjacency_list, which
# CGAL's Polygon_mesh_slicer instantiates; nothing in our code is involved.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/mesh_check.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
