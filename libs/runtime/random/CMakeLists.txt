# Platform-independent seeded random numbers (std only).
add_library(gnc_random STATIC src/random_source.cpp)
target_include_directories(gnc_random PUBLIC include)
