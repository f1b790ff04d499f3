# Loaded after CMake's compiler rules (CMAKE_USER_MAKE_RULES_OVERRIDE of sparc-leon.cmake):
# no -fPIC/-fPIE for the LEON2 image, whatever CMAKE_POSITION_INDEPENDENT_CODE says.
foreach(lang C CXX)
  set(CMAKE_${lang}_COMPILE_OPTIONS_PIC "")
  set(CMAKE_${lang}_COMPILE_OPTIONS_PIE "")
endforeach()
