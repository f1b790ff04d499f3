# Environment simulation (host: SUNDIALS CVODE).
find_package(SUNDIALS 6.4 REQUIRED)
file(GLOB sim_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(gnc_sim STATIC ${sim_sources})
target_include_directories(gnc_sim PUBLIC include)
target_link_libraries(gnc_sim PUBLIC Eigen3::Eigen gnc_guidance gnc_models gnc_models_io gnc_msg gnc_random gnc_scenario
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunnonlinsolfixedpoint_shared)
