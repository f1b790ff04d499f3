# Topic values (portable: std only).
add_library(gnc_msg STATIC src/names.cpp)
target_include_directories(gnc_msg PUBLIC include)
