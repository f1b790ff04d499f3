# CMake toolchain file: the LEON2 (pure SPARC V8) flight configuration, i.e. Debian's SPARC
# cross compiler with newlib (scripts/leon2/build-newlib.sh must have run), the shim headers,
# -fno-exceptions -fno-rtti and no PIC. The flags come from scripts/leon2/common.sh, the one
# place that defines them. Used by scripts/check-portable.sh with -DGNC_PORTABLE_ONLY=ON.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR sparc)
set(CMAKE_C_COMPILER sparc64-linux-gnu-gcc-12)
set(CMAKE_CXX_COMPILER sparc64-linux-gnu-g++-12)
set(CMAKE_AR sparc64-linux-gnu-ar)
set(CMAKE_RANLIB sparc64-linux-gnu-ranlib)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

execute_process(
  COMMAND bash -c "source '${CMAKE_CURRENT_LIST_DIR}/common.sh' && printf '%s\\n%s' \"$LEON2_CFLAGS\" \"$LEON2_CXXFLAGS\""
  OUTPUT_VARIABLE _leon2_flags RESULT_VARIABLE _leon2_rc)
if(NOT _leon2_rc EQUAL 0)
  message(FATAL_ERROR "sparc-leon.cmake: cannot read the flags from ${CMAKE_CURRENT_LIST_DIR}/common.sh")
endif()
string(REPLACE "\n" ";" _leon2_flags "${_leon2_flags}")
list(GET _leon2_flags 0 CMAKE_C_FLAGS_INIT)
list(GET _leon2_flags 1 CMAKE_CXX_FLAGS_INIT)

# The project turns on position-independent code; the flight image is not PIC.
set(CMAKE_USER_MAKE_RULES_OVERRIDE "${CMAKE_CURRENT_LIST_DIR}/sparc-leon-rules.cmake")
