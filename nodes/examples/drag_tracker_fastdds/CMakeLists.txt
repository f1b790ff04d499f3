# gnc-example-drag-tracker-fastdds: C++ on Fast DDS, with its own fastddsgen run over idl/ (the
# types only; it links Fast DDS and Fast CDR, nothing of this project).
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(topics Tick NavEstimate ReferenceTrajectory BankCommand NodeStatus RunResult)
set(gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${gen})
set(idl_files)
set(gen_sources)
set(gen_outputs)
foreach(t ${topics})
  list(APPEND idl_files ${PROJECT_SOURCE_DIR}/idl/${t}.idl)
  list(APPEND gen_sources ${gen}/${t}.cxx ${gen}/${t}PubSubTypes.cxx)
  list(APPEND gen_outputs ${gen}/${t}.h ${gen}/${t}.cxx ${gen}/${t}PubSubTypes.h ${gen}/${t}PubSubTypes.cxx)
endforeach()
add_custom_command(
  OUTPUT ${gen_outputs}
  COMMAND ${FASTDDSGEN} -replace -d ${gen} ${idl_files}
  DEPENDS ${idl_files}
  COMMENT "fastddsgen idl/*.idl (the external Fast DDS example's own types)"
  VERBATIM)
set_source_files_properties(${gen_sources} PROPERTIES COMPILE_OPTIONS "-w")
add_executable(gnc-example-drag-tracker-fastdds main.cpp ${gen_sources})
# The generated headers exist before main.cpp compiles (the Makefile generator orders a source
# only after the outputs it is known to include, unknown on a first build).
add_custom_target(gnc_example_fastdds_idl DEPENDS ${gen_outputs})
add_dependencies(gnc-example-drag-tracker-fastdds gnc_example_fastdds_idl)
target_include_directories(gnc-example-drag-tracker-fastdds PRIVATE ${gen})
target_link_libraries(gnc-example-drag-tracker-fastdds PRIVATE fastrtps fastcdr)
