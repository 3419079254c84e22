# The particle lattice alone (no dependencies): the solver seeds boxes on it (isph::lattice).
add_library(isph_lattice src/lattice.cpp)
target_include_directories(isph_lattice PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:include>)
set_target_properties(isph_lattice PROPERTIES EXPORT_NAME lattice)
install(TARGETS isph_lattice EXPORT isphTargets ARCHIVE DESTINATION lib)

add_library(isph_geom src/extruded_profile.cpp src/mesh_io.cpp src/mass_properties.cpp src/mesh_check.cpp src/mesh_seed.cpp src/mesh_ply.cpp src/wall_coverage.cpp)
target_include_directories(isph_geom PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:include>)
target_link_libraries(isph_geom PUBLIC isph_lattice PRIVATE CGAL::CGAL assimp::assimp fmt::fmt OpenMP::OpenMP_CXX)
# GCC 12 reports a false -Wmaybe-uninitialized deep inside Boost.Graph's adjacency_list, which
# CGAL's Polygon_mesh_slicer instantiates; nothing in our code is involved.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/mesh_check.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
# Installed as isph::geom (the top-level CMakeLists.txt, "cmake --install").
# A program built on the installed library compiles its headers (Eigen's types) for the same
# instructions, or their alignment would not agree.
target_compile_options(isph_geom INTERFACE "$<INSTALL_INTERFACE:${ISPH_ARCH_FLAGS}>")
set_target_properties(isph_geom PROPERTIES EXPORT_NAME geom)
install(TARGETS isph_geom EXPORT isphTargets ARCHIVE DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
