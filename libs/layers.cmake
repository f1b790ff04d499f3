# The layers of libs/ and the rule between them (docs/architecture.md, "Layers"):
#   flight   portable flight software; links only flight libraries and Eigen3::Eigen
#   runtime  what runs a flight on the ground
#   offline  what is computed before a flight
#   tools    what works on runs
# A flight library links only flight libraries and Eigen3::Eigen; a runtime library, and a node
# executable, only flight and runtime libraries and packages (never offline or tools: no node
# process carries the optimal-control code); offline and tools libraries may link any layer.
# gnc_add_layer(LAYER) adds libs/LAYER/* in sorted order and records which targets each folder
# defines; gnc_check_layers() (after every folder is added: targets may link targets of later
# folders) stops the configuration, naming both targets and folders, at a link that breaks the
# rule. GNC_LIBS_DIR: the libs folder (tests/layers points it at its own small trees).
if(NOT DEFINED GNC_LIBS_DIR)
  set(GNC_LIBS_DIR ${CMAKE_CURRENT_LIST_DIR})
endif()

macro(gnc_add_layer gnc_layer)
  file(GLOB gnc_children RELATIVE ${GNC_LIBS_DIR} ${GNC_LIBS_DIR}/${gnc_layer}/*/CMakeLists.txt)
  list(SORT gnc_children)
  foreach(gnc_child ${gnc_children})
    get_filename_component(gnc_dir ${gnc_child} DIRECTORY)
    if(GNC_ONLY STREQUAL "" OR "libs/${gnc_dir}" MATCHES "${GNC_ONLY}")
      add_subdirectory(${GNC_LIBS_DIR}/${gnc_dir} ${CMAKE_BINARY_DIR}/libs/${gnc_dir})
      get_property(gnc_targets DIRECTORY ${GNC_LIBS_DIR}/${gnc_dir} PROPERTY BUILDSYSTEM_TARGETS)
      foreach(gnc_target ${gnc_targets})
        set_property(GLOBAL APPEND PROPERTY GNC_LAYER_${gnc_layer} ${gnc_target})
        set_property(GLOBAL PROPERTY GNC_FOLDER_OF_${gnc_target} libs/${gnc_dir})
      endforeach()
    endif()
  endforeach()
endmacro()

# The libraries target T links directly (LINK_LIBRARIES; $<LINK_ONLY:...> unwrapped) into VAR.
function(gnc_direct_links t var)
  get_target_property(type ${t} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    get_target_property(links ${t} INTERFACE_LINK_LIBRARIES)
  else()
    get_target_property(links ${t} LINK_LIBRARIES)
  endif()
  set(out)
  if(links)
    foreach(l ${links})
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" l "${l}")
      list(APPEND out ${l})
    endforeach()
  endif()
  set(${var} ${out} PARENT_SCOPE)
endfunction()

# Appends to VAR "\n  T (FOLDER) links L (FOLDER)" for every direct link of target T that is
# neither in ALLOWED (a list of targets) nor, with PACKAGES, a target or library from outside
# libs/ (an imported package, a system library).
function(gnc_forbidden_links t allowed packages var)
  get_target_property(type ${t} TYPE)
  if(type STREQUAL "UTILITY")
    return()
  endif()
  get_property(folder GLOBAL PROPERTY GNC_FOLDER_OF_${t})
  if(NOT folder)
    get_target_property(folder ${t} SOURCE_DIR)
    file(RELATIVE_PATH folder ${CMAKE_SOURCE_DIR} ${folder})
  endif()
  gnc_direct_links(${t} links)
  set(out "${${var}}")
  foreach(l ${links})
    get_property(where GLOBAL PROPERTY GNC_FOLDER_OF_${l})
    if(l IN_LIST allowed OR (packages AND NOT where))
      continue()
    endif()
    if(where)
      set(where " (${where})")
    endif()
    string(APPEND out "\n  ${t} (${folder}) links ${l}${where}")
  endforeach()
  set(${var} "${out}" PARENT_SCOPE)
endfunction()

# gnc_check_layers([NODES folder...]): NODES are the folders of the node executables (each links
# only flight and runtime libraries and packages: a node executable links only what it runs).
function(gnc_check_layers)
  cmake_parse_arguments(arg "" "" "NODES" ${ARGN})
  get_property(flight GLOBAL PROPERTY GNC_LAYER_flight)
  get_property(runtime GLOBAL PROPERTY GNC_LAYER_runtime)
  set(flight_errors)
  foreach(t ${flight})
    gnc_forbidden_links(${t} "${flight};Eigen3::Eigen" OFF flight_errors)
  endforeach()
  set(runtime_errors)
  foreach(t ${runtime})
    gnc_forbidden_links(${t} "${flight};${runtime}" ON runtime_errors)
  endforeach()
  set(node_errors)
  foreach(dir ${arg_NODES})
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t ${targets})
      gnc_forbidden_links(${t} "${flight};${runtime}" ON node_errors)
    endforeach()
  endforeach()
  set(message)
  if(flight_errors)
    string(APPEND message "\na flight library links only flight libraries and Eigen3::Eigen:${flight_errors}")
  endif()
  if(runtime_errors)
    string(APPEND message "\na runtime library links only flight and runtime libraries and packages:${runtime_errors}")
  endif()
  if(node_errors)
    string(APPEND message "\na node executable links only flight and runtime libraries and packages:${node_errors}")
  endif()
  if(message)
    message(FATAL_ERROR "layer rule broken (docs/architecture.md, \"Layers\"):${message}")
  endif()
endfunction()
