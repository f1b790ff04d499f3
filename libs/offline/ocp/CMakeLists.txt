# Optimal-control engine (host: Ipopt): transcription derivatives by forward AD, Ipopt adapter,
# KKT-based parametric sensitivity analysis, validity limits.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_library(gnc_ocp STATIC src/ipopt_solver.cpp src/process_pool.cpp src/sensitivity_analysis.cpp
            src/validity_limits.cpp)
target_include_directories(gnc_ocp PUBLIC include)
target_link_libraries(gnc_ocp PUBLIC gnc_sensitivity gnc_models Eigen3::Eigen PRIVATE PkgConfig::IPOPT)
set_property(GLOBAL APPEND PROPERTY GNC_CLI_LIBS gnc_ocp)
