add_library(isph_scene scene/scene.cpp scene/scene_settings.cpp scene/read_mesh.cpp
                       scene/read_probes.cpp scene/read_body.cpp scene/read_bed.cpp scene/read_motion.cpp scene/read_wavemaker.cpp scene/seed_particles.cpp)
target_include_directories(isph_scene PUBLIC scene)
target_link_libraries(isph_scene PUBLIC isph_core isph_geom PRIVATE yaml-cpp fmt::fmt)

# What a structure run is judged by (DIR/metrics.csv): a library, so that the tests check it.
add_library(isph_metrics isph/metrics.cpp isph/run_json.cpp)
target_include_directories(isph_metrics PUBLIC isph)
target_link_libraries(isph_metrics PUBLIC isph_scene isph_core PRIVATE fmt::fmt)

# --ranks N: the programs start themselves under mpiexec (the one FindMPI found, or $ISPH_MPIEXEC).
add_library(isph_launch launch/over_ranks.cpp)
target_include_directories(isph_launch PUBLIC launch)
target_compile_definitions(isph_launch PRIVATE ISPH_MPIEXEC_EXECUTABLE="${MPIEXEC_EXECUTABLE}")
target_link_libraries(isph_launch PRIVATE fmt::fmt)

add_executable(isph isph/main.cpp isph/run.cpp isph/seed.cpp isph/mesh_check_cmd.cpp
                    isph/compare.cpp isph/report.cpp isph/keys.cpp)
target_include_directories(isph PRIVATE isph)
target_link_libraries(isph PRIVATE isph_metrics)
target_link_libraries(isph PRIVATE isph_scene isph_core isph_geom isph_launch CLI11::CLI11 fmt::fmt)

add_executable(isph-bench bench/bench.cpp)
target_link_libraries(isph-bench PRIVATE isph_scene isph_core isph_geom isph_launch CLI11::CLI11 fmt::fmt)
target_link_libraries(isph-bench PRIVATE isph_render)

# The off-screen renderer: OSMesa only (a libGL linked before it would draw nothing).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
# Plots (time series, validation curves) drawn by gnuplot, run as a program (gnuplot-nox).
add_library(isph_plot plot/plot.cpp plot/readable_unit.cpp)
target_include_directories(isph_plot PUBLIC plot)
target_link_libraries(isph_plot PRIVATE fmt::fmt)

# Text in the frames: FreeType with DejaVu Sans (fonts-dejavu-core), its file found here.
find_package(Freetype REQUIRED)
find_file(ISPH_FONT_FILE DejaVuSans.ttf
          PATHS /usr/share/fonts/truetype/dejavu /usr/share/fonts/TTF /usr/share/fonts/dejavu
          NO_DEFAULT_PATH)
if(NOT ISPH_FONT_FILE)
  message(FATAL_ERROR "DejaVuSans.ttf not found: install fonts-dejavu-core "
                      "(scripts/install-deps.sh) or give -DISPH_FONT_FILE=/path/to/a/font.ttf")
endif()
# 3D surfaces of the water and the soil: OpenVDB's level sets (Debian's find module; it needs
# Boost.Iostreams, and it turns BUILD_SHARED_LIBS on, which our static libraries undo).
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)
unset(BUILD_SHARED_LIBS)
add_library(isph_render render/csv_table.cpp render/text.cpp render/renderer.cpp render/camera.cpp
                        render/legend.cpp render/profile_line.cpp render/render_run.cpp render/structures.cpp
                        render/surface.cpp)
target_include_directories(isph_render PUBLIC render)
target_compile_definitions(isph_render PRIVATE ISPH_FONT_FILE="${ISPH_FONT_FILE}")
target_link_libraries(isph_render PRIVATE Freetype::Freetype OpenVDB::openvdb yaml-cpp)
target_link_libraries(isph_render PUBLIC isph_core isph_geom isph_plot PRIVATE isph_scene PkgConfig::OSMESA PNG::PNG fmt::fmt)
target_link_libraries(isph PRIVATE isph_render)
install(TARGETS isph isph-bench RUNTIME DESTINATION bin)
