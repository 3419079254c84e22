add_library(isph_scene scene/scene.cpp)
target_include_directories(isph_scene PUBLIC scene)
target_link_libraries(isph_scene PUBLIC isph_core isph_geom PRIVATE yaml-cpp fmt::fmt)

add_executable(isph isph/main.cpp isph/run.cpp)
target_link_libraries(isph PRIVATE isph_scene isph_core CLI11::CLI11 fmt::fmt)

add_executable(isph-bench bench/bench.cpp)
target_link_libraries(isph-bench PRIVATE isph_scene isph_core CLI11::CLI11 fmt::fmt)
