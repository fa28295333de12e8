# `cmake --install` puts the framework, its headers, the plugins, the CLI and
# a CMake package in place, so a user's project can
#   find_package(ladderflow REQUIRED)
#   ladderflow_add_plugin(registration_mine SOURCES my_node.cpp)
include(CMakePackageConfigHelpers)

install(TARGETS ladderflow_framework EXPORT ladderflowTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY framework/include/ladderflow DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES framework/plugin_entry/plugin_entry.cpp DESTINATION ${CMAKE_INSTALL_DATADIR}/ladderflow)
install(FILES cmake/LadderflowPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ladderflow)
install(TARGETS ladderflow RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${LADDERFLOW_PLUGIN_OUTPUT_DIR}/ DESTINATION ${LADDERFLOW_PLUGIN_INSTALL_DIR}
  FILES_MATCHING PATTERN "libladderflow_*.so")

install(EXPORT ladderflowTargets NAMESPACE ladderflow:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ladderflow)
configure_package_config_file(cmake/ladderflowConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ladderflowConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ladderflow
  PATH_VARS CMAKE_INSTALL_DATADIR CMAKE_INSTALL_LIBDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ladderflowConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ladderflowConfig.cmake ${PROJECT_BINARY_DIR}/ladderflowConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ladderflow)
