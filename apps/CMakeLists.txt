add_library(isph_scene scene/scene.cpp)
target_include_directories(isph_scene PUBLIC scene)
target_link_libraries(isph_scene PUBLIC isph_core isph_geom PRIVATE yaml-cpp fmt::fmt)

# What a structure run is judged by (DIR/metrics.csv): a library, so that the tests check it.
add_library(isph_metrics isph/metrics.cpp)
target_include_directories(isph_metrics PUBLIC isph)
target_link_libraries(isph_metrics PUBLIC isph_scene isph_core PRIVATE fmt::fmt)

add_executable(isph isph/main.cpp isph/run.cpp isph/seed.cpp isph/mesh_check_cmd.cpp
                    isph/compare.cpp isph/report.cpp)
target_include_directories(isph PRIVATE isph)
target_link_libraries(isph PRIVATE isph_metrics)
target_link_libraries(isph PRIVATE isph_scene isph_core isph_geom CLI11::CLI11 fmt::fmt)

add_executable(isph-bench bench/bench.cpp)
target_link_libraries(isph-bench PRIVATE isph_scene isph_core isph_geom CLI11::CLI11 fmt::fmt)
target_link_libraries(isph-bench PRIVATE isph_render)

# The off-screen renderer: OSMesa only (a libGL linked before it would draw nothing).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
add_library(isph_render render/csv_table.cpp render/font.cpp render/line_plot.cpp render/renderer.cpp
                        render/render_run.cpp render/structures.cpp)
target_include_directories(isph_render PUBLIC render)
target_link_libraries(isph_render PUBLIC isph_core isph_geom PRIVATE isph_scene PkgConfig::OSMESA PNG::PNG fmt::fmt)
target_link_libraries(isph PRIVATE isph_render)
install(TARGETS isph isph-bench RUNTIME DESTINATION bin)
