# ladderflow_add_plugin(<family>[_<name>] SOURCES <files>... [LIBRARIES <libs>...])
#
# Builds one plugin library, libladderflow_<name>.so, from node source files
# (each ending in LADDERFLOW_REGISTER_NODE), adds the library's registry and
# exported entry points, and places it in the plugin folder. Used in the tree
# and, through find_package(ladderflow), by plugins built outside it.
get_filename_component(_ladderflow_plugin_cmake_dir "${CMAKE_CURRENT_LIST_FILE}" DIRECTORY)

function(ladderflow_add_plugin name)
  cmake_parse_arguments(ARG "" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "ladderflow_add_plugin(${name}): no SOURCES")
  endif()
  if(TARGET ladderflow_framework)
    set(_entry "${PROJECT_SOURCE_DIR}/framework/plugin_entry/plugin_entry.cpp")
    set(_framework ladderflow_framework)
  else()
    set(_entry "${LADDERFLOW_PLUGIN_ENTRY_SOURCE}")
    set(_framework ladderflow::framework)
  endif()
  set(_target ladderflow_${name})
  add_library(${_target} MODULE ${ARG_SOURCES} ${_entry})
  target_link_libraries(${_target} PRIVATE ${_framework} Boost::boost ${ARG_LIBRARIES})
  set_target_properties(${_target} PROPERTIES
    PREFIX "lib" OUTPUT_NAME ladderflow_${name}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${_target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY})
  elseif(DEFINED LADDERFLOW_PLUGIN_OUTPUT_DIR)
    set_target_properties(${_target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${LADDERFLOW_PLUGIN_OUTPUT_DIR})
  endif()
endfunction()
