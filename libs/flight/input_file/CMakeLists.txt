# Opening an input file at the door (host only, POSIX; not built for SPARC): regular files only,
# a size limit per kind of file, checked before anything is read (docs/scenario.md, "Input
# files"). It sits in the flight layer beside the host-only targets that read files through it
# (gnc_models_io, gnc_catalog_file); the runtime and tools libraries use it too.
if(NOT GNC_PORTABLE_ONLY)
  add_library(gnc_input_file STATIC src/input_file.cpp)
  target_include_directories(gnc_input_file PUBLIC include)
endif()
