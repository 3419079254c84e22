add_library(isph_geom src/lattice.cpp)
target_include_directories(isph_geom PUBLIC include)
