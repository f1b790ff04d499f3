# gnc-example-drag-tracker-cyclone: C on Eclipse Cyclone DDS (Debian's cyclonedds-dev), with the
# types idlc generates from idl/ (the C language mapping; no option beyond the default
# extensibility, final: plain CDR).
find_package(CycloneDDS REQUIRED)
set(topics Tick NavEstimate ReferenceTrajectory BankCommand NodeStatus RunResult)
set(idl_files)
foreach(t ${topics})
  list(APPEND idl_files ${PROJECT_SOURCE_DIR}/idl/${t}.idl)
endforeach()
idlc_generate(TARGET gnc_example_cyclone_types FILES ${idl_files} DEFAULT_EXTENSIBILITY final)
add_executable(gnc-example-drag-tracker-cyclone main.c)
target_link_libraries(gnc-example-drag-tracker-cyclone PRIVATE gnc_example_cyclone_types CycloneDDS::ddsc m)
