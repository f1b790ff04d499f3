cmake_minimum_required(VERSION 3.25)
project(mars_entry_gnc VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# Bit-identical results across processes, builds and (later) SPARC: no FMA contraction.
add_compile_options(-Wall -Wextra -ffp-contract=off)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# GNC_PORTABLE_ONLY builds just the flight-software libraries (the folders of libs/ that hold a
# file named PORTABLE: std + Eigen only), e.g. with the SPARC cross compiler
# (scripts/check-portable.sh). Everything host-side is skipped.
option(GNC_PORTABLE_ONLY "Build only the portable flight-software libraries" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

if(GNC_PORTABLE_ONLY)
  file(GLOB markers RELATIVE ${CMAKE_SOURCE_DIR} libs/*/PORTABLE)
  list(SORT markers)
  foreach(marker ${markers})
    get_filename_component(dir ${marker} DIRECTORY)
    add_subdirectory(${dir})
  endforeach()
  return()
endif()

find_package(Threads REQUIRED)
enable_testing()

# Every library, node and test folder carries its own CMakeLists.txt; they are added in
# sorted order. Targets may link targets defined in a later folder (CMake resolves them at
# generate time).
# GNC_ONLY (developer aid while several folders are in progress): a regular expression; only
# folders whose path matches it are added, e.g. -DGNC_ONLY="msg|bus|models".
set(GNC_ONLY "" CACHE STRING "Regular expression of folders to add (empty: all)")
foreach(area libs nodes tests)
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_SOURCE_DIR} ${area}/*/CMakeLists.txt)
  list(SORT children)
  foreach(child ${children})
    get_filename_component(dir ${child} DIRECTORY)
    if(GNC_ONLY STREQUAL "" OR dir MATCHES "${GNC_ONLY}")
      add_subdirectory(${dir})
    endif()
  endforeach()
endforeach()
