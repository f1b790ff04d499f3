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

# libs/ is grouped in layers (docs/architecture.md): flight (portable flight software: std +
# Eigen only, cross-compiled for SPARC), runtime (simulation, scenario, transport, node classes,
# launch, recording), offline (optimal control, catalog preparation) and tools (replay,
# campaigns, plots). libs/layers.cmake checks the rule at configure time.
# GNC_PORTABLE_ONLY builds just the flight libraries (libs/flight/*), e.g. with the SPARC cross
# compiler (scripts/check-portable.sh). Everything host-side is skipped.
option(GNC_PORTABLE_ONLY "Build only the portable flight-software libraries" OFF)
# GNC_ONLY (developer aid while several folders are in progress): a regular expression; only
# folders whose path matches it are added, e.g. -DGNC_ONLY="msg|bus|models".
set(GNC_ONLY "" CACHE STRING "Regular expression of folders to add (empty: all)")
include(libs/layers.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

if(GNC_PORTABLE_ONLY)
  gnc_add_layer(flight)
  gnc_check_layers()
  return()
endif()

find_package(Threads REQUIRED)
enable_testing()

# GNC_SANITIZE: AddressSanitizer and UndefinedBehaviorSanitizer on every target, halting at the
# first error. GNC_FUZZ (clang only; implies GNC_SANITIZE): also libFuzzer's coverage
# instrumentation and the harnesses of tests/fuzz, so one build tree serves both the sanitized
# unit tests and the fuzzers (scripts/sanitize.sh, scripts/fuzz.sh, docs/testing.md).
option(GNC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GNC_FUZZ "Build the libFuzzer harnesses (clang), with the sanitizers" OFF)
if(GNC_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "GNC_FUZZ needs clang (Debian package clang): -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()
if(GNC_SANITIZE OR GNC_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GNC_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Every library, node and test folder carries its own CMakeLists.txt; they are added in
# sorted order within each area: the libraries layer by layer, the nodes, the tests
# (tests/<layer>/<lib> mirrors libs/, tests/nodes/<node> mirrors nodes/), the LEON2 tests, the
# fuzz harnesses (tests/fuzz, empty unless GNC_SANITIZE or GNC_FUZZ), and last the benchmarks
# (tests/bench links test kits of the folders before it). Targets may link targets defined in
# a later folder (CMake resolves them at generate time).
foreach(layer flight runtime offline tools)
  gnc_add_layer(${layer})
endforeach()
set(node_folders)  # of the node executables (nodes/gnc, the command line, may link every layer)
foreach(area nodes tests/flight tests/runtime tests/offline tests/tools tests/nodes tests/layers tests/leon2 tests/fuzz tests/bench)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${area}/CMakeLists.txt)
    set(children ${area}/CMakeLists.txt)
  else()
    file(GLOB children RELATIVE ${CMAKE_SOURCE_DIR} ${area}/*/CMakeLists.txt)
    list(SORT children)
  endif()
  foreach(child ${children})
    get_filename_component(dir ${child} DIRECTORY)
    if(GNC_ONLY STREQUAL "" OR dir MATCHES "${GNC_ONLY}")
      add_subdirectory(${dir})
      if(dir MATCHES "^nodes/" AND NOT dir STREQUAL "nodes/gnc")
        list(APPEND node_folders ${CMAKE_SOURCE_DIR}/${dir})
      endif()
    endif()
  endforeach()
endforeach()
gnc_check_layers(NODES ${node_folders})
