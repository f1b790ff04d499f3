# The oracle of a Monte Carlo case (docs/montecarlo.md, "Oracle"): an optimal-control problem on
# the case's exact world (Ipopt, exact derivatives), its bank commands and their truth flight.
add_library(gnc_oracle STATIC src/command.cpp src/flight.cpp src/oracle.cpp src/world.cpp)
target_include_directories(gnc_oracle PUBLIC include)
target_link_libraries(gnc_oracle PUBLIC gnc_ocp gnc_sim gnc_entry gnc_nodes gnc_scenario gnc_guidance)
