# The core: node interface, typed values, plugin loader, graph loader and
# validator, executor. No PCL here.
add_library(ladderflow_framework SHARED
  src/value.cpp
  src/contract.cpp
  src/node.cpp
  src/errors.cpp
  src/plugin_registry.cpp
  src/graph_parser.cpp
  src/graph_validator.cpp
  src/graph_params.cpp
  src/nearest_names.cpp
  src/graph_tracking.cpp
  src/executor.cpp
  src/single_node.cpp
)
add_library(ladderflow::framework ALIAS ladderflow_framework)
target_include_directories(ladderflow_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ladderflow_framework
  PUBLIC Eigen3::Eigen
  PRIVATE Boost::filesystem yaml-cpp ${CMAKE_DL_LIBS} pthread)
set_target_properties(ladderflow_framework PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION 0 EXPORT_NAME framework)
