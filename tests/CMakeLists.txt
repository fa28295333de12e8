find_package(GTest REQUIRED)
include(GoogleTest)

# A plugin built for another framework ABI, which the registry must refuse.
set(ABI_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/abi_plugins)
ladderflow_add_plugin(abi_mismatch SOURCES plugins/abi_mismatch_node.cpp OUTPUT_DIRECTORY ${ABI_PLUGIN_DIR})
target_compile_definitions(ladderflow_abi_mismatch PRIVATE LADDERFLOW_ABI_VERSION=999)

add_executable(ladderflow_tests
  support/test_support.cpp
  unit/test_graph_parser.cpp
  unit/test_validator.cpp
  unit/test_executor.cpp
  unit/test_bad_graphs.cpp
  unit/test_plugin_registry.cpp
  unit/test_cli.cpp
  unit/test_cli_tools.cpp
  unit/test_io.cpp
  unit/test_cloud_files.cpp
  unit/test_pcd_files.cpp
  unit/test_reader_regressions.cpp
  unit/test_graph_input_limits.cpp
  unit/test_plugin_trust.cpp
  unit/test_hostile_inputs.cpp
  unit/test_io_pcl.cpp
  unit/test_io_pcl_models.cpp
  unit/test_plugin_binding.cpp
  unit/test_session.cpp
  unit/test_eval_runs.cpp
  unit/test_track.cpp
  unit/test_eval_report.cpp
  # PCL-free, checked against what PCL reads (through io.read_cloud).
  ${PROJECT_SOURCE_DIR}/plugins/io/ply_file.cpp
  unit/test_geometry_plugins.cpp
  unit/test_filter_plugins.cpp
  unit/test_feature_plugins.cpp
  unit/test_ladder_plugins.cpp
  unit/test_close_views.cpp
  unit/test_attached_clusters.cpp
  unit/test_model_coverage.cpp
  unit/test_gravity_ties.cpp
  unit/test_floor_and_view_edges.cpp
  unit/test_speed_plugins.cpp
  simulation/test_simulation.cpp
  simulation/test_sensor_attitudes.cpp
  simulation/test_simulation_cli.cpp
  simulation/test_sequences.cpp
  simulation/test_sequences_cli.cpp
  graphs/test_ladder_graphs.cpp
  graphs/test_ladder_attitudes.cpp)
target_link_libraries(ladderflow_tests PRIVATE ladderflow_session ladderflow_framework ladderflow_simulation
  ladderflow_evaluation GTest::gtest_main nlohmann_json::nlohmann_json)
# eval --report's writer and scene facts, from the CLI's sources.
target_link_libraries(ladderflow_tests PRIVATE ladderflow_eval_report)
target_compile_definitions(ladderflow_tests PRIVATE
  LADDERFLOW_CLI="$<TARGET_FILE:ladderflow>"
  LADDERFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LADDERFLOW_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp"
  LADDERFLOW_ABI_PLUGIN_DIR="${ABI_PLUGIN_DIR}")
# The tests load plugins and run the CLI: build them first.
add_dependencies(ladderflow_tests ladderflow ladderflow_abi_mismatch
  ladderflow_testing ladderflow_io ladderflow_io_pcl ladderflow_filters ladderflow_geometry ladderflow_features ladderflow_registration ladderflow_registration_fpfh ladderflow_verification)
gtest_discover_tests(ladderflow_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)

# A plugin built outside the tree against an install, dropped into
# LADDERFLOW_PLUGIN_PATH.
add_test(NAME InstallAndBuildExamplePlugin
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install_example.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/install_example)

# plugins/common's replacements of PCL calls, checked against PCL (and
# against brute force): this target alone sees PCL, as a plugin does.
find_package(MPI COMPONENTS C REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree search segmentation)
add_executable(ladderflow_plugin_internal_tests plugin_internals/test_plugin_internals.cpp)
target_include_directories(ladderflow_plugin_internal_tests PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(ladderflow_plugin_internal_tests PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(ladderflow_plugin_internal_tests PRIVATE ladderflow_framework ${PCL_LIBRARIES} GTest::gtest_main)
gtest_discover_tests(ladderflow_plugin_internal_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)

# The PCL classes the plugins compile from PCL's templates (io's normal
# estimation, the compute families' filters and plane fit) against the
# bits of PCL's own libraries, which this program links.
add_executable(ladderflow_pcl_template_tests support/test_support.cpp unit/test_io_normals.cpp
  unit/test_pcl_templates_in_plugins.cpp)
target_include_directories(ladderflow_pcl_template_tests PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(ladderflow_pcl_template_tests PRIVATE ${PCL_DEFINITIONS}
  LADDERFLOW_CLI="$<TARGET_FILE:ladderflow>" LADDERFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LADDERFLOW_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
target_link_libraries(ladderflow_pcl_template_tests PRIVATE ladderflow_framework ${PCL_LIBRARIES} GTest::gtest_main)
add_dependencies(ladderflow_pcl_template_tests ladderflow_io ladderflow_filters)
gtest_discover_tests(ladderflow_pcl_template_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)

# The Python module's tests (tests/python, pytest), when apps/python found
# Python 3 and pybind11 and built the module.
if(TARGET ladderflow_python)
  set(python_test_environment
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;LADDERFLOW_SOURCE_DIR=${PROJECT_SOURCE_DIR};LADDERFLOW_BUILD_DIR=${PROJECT_BINARY_DIR};LADDERFLOW_CMAKE=${CMAKE_COMMAND}")
  set(python_test_capture "")
  if(LADDERFLOW_SANITIZE)
    # The interpreter is not instrumented, the module is: ASan's runtime
    # must come first (LD_PRELOAD), and libstdc++ with it, or ASan's
    # __cxa_throw interceptor, resolved when the runtime starts, finds no
    # __cxa_throw (python links no libstdc++) and the module's first
    # exception is a CHECK failure. CPython does not free everything at
    # exit, so no leak check in it (nor in the CLI it starts; the other
    # tests check those). --capture=sys: a sanitizer's report on fd 2 is
    # not lost in pytest's capture when the process stops.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      set(asan_runtime_name libasan.so)
    else()
      set(asan_runtime_name libclang_rt.asan-${CMAKE_SYSTEM_PROCESSOR}.so)
    endif()
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${asan_runtime_name}
                    OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                    OUTPUT_VARIABLE cxx_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(IS_ABSOLUTE "${asan_runtime}" AND EXISTS "${asan_runtime}" AND IS_ABSOLUTE "${cxx_runtime}" AND EXISTS "${cxx_runtime}")
      list(APPEND python_test_environment "LD_PRELOAD=${asan_runtime} ${cxx_runtime}")
    else()
      message(WARNING "PythonModule: the sanitizer runtime (${asan_runtime_name}) or libstdc++ was not found, "
                      "the instrumented module cannot be loaded into python")
    endif()
    set(python_test_capture --capture=sys)
  endif()
  add_test(NAME PythonModule COMMAND ${LADDERFLOW_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${python_test_capture}
           ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(PythonModule PROPERTIES TIMEOUT 900 ENVIRONMENT "${python_test_environment}")
  if(LADDERFLOW_SANITIZE AND CMAKE_VERSION VERSION_LESS 3.22)
    set_property(TEST PythonModule APPEND PROPERTY ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  elseif(LADDERFLOW_SANITIZE)
    # After the caller's own ASAN_OPTIONS (the last of a flag counts).
    set_tests_properties(PythonModule PROPERTIES ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
  endif()
else()
  message(STATUS "tests/python is not registered: the Python module is not built")
endif()

# issue #10's faster building blocks against the PCL routines they replace.
add_executable(ladderflow_speed_internal_tests unit/test_radius_grid.cpp unit/test_plane_ransac_simd.cpp)
target_include_directories(ladderflow_speed_internal_tests PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(ladderflow_speed_internal_tests PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(ladderflow_speed_internal_tests PRIVATE ladderflow_framework ${PCL_LIBRARIES} pcl_filters GTest::gtest_main)
gtest_discover_tests(ladderflow_speed_internal_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
