# The layers of libs/ and the rule between them (docs/architecture.md, "Layers"):
#   flight   portable flight software; links only flight libraries and Eigen3::Eigen
#   runtime  what runs a flight on the ground
#   offline  what is computed before a flight
#   tools    what works on runs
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

function(gnc_check_layers)
  get_property(flight GLOBAL PROPERTY GNC_LAYER_flight)
  set(errors)
  foreach(t ${flight})
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "UTILITY")
      continue()
    endif()
    get_property(folder GLOBAL PROPERTY GNC_FOLDER_OF_${t})
    gnc_direct_links(${t} links)
    foreach(l ${links})
      if(l STREQUAL "Eigen3::Eigen" OR l IN_LIST flight)
        continue()
      endif()
      get_property(where GLOBAL PROPERTY GNC_FOLDER_OF_${l})
      if(where)
        set(where " (${where})")
      endif()
      string(APPEND errors "\n  ${t} (${folder}) links ${l}${where}")
    endforeach()
  endforeach()
  if(errors)
    message(FATAL_ERROR "layer rule broken: a flight library links only flight libraries and "
      "Eigen3::Eigen (docs/architecture.md, \"Layers\"):${errors}")
  endif()
endfunction()
