# libFuzzer targets for what reads files from outside: graphs, scenes,
# clouds and meshes. Built with clang only (LADDERFLOW_FUZZ=ON, see
# docs/reliability.md); cmake/Sanitizers.cmake instruments the project's
# code for coverage, these executables add libFuzzer's main.
find_package(MPI COMPONENTS C REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common io kdtree search features)

set(_io ${PROJECT_SOURCE_DIR}/plugins/io)

function(ladderflow_add_fuzzer name)
  cmake_parse_arguments(ARG "" "EXTENSION" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES})
  if(ARG_EXTENSION)
    target_compile_definitions(${name} PRIVATE LADDERFLOW_FUZZ_EXTENSION="${ARG_EXTENSION}")
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

ladderflow_add_fuzzer(fuzz_graph SOURCES fuzz_graph.cpp LIBRARIES ladderflow_framework)
target_compile_definitions(fuzz_graph PRIVATE LADDERFLOW_FUZZ_PLUGIN_DIR="${LADDERFLOW_PLUGIN_OUTPUT_DIR}")
# The validator configures nodes: the testing family needs no PCL.
add_dependencies(fuzz_graph ladderflow_testing)

ladderflow_add_fuzzer(fuzz_scene SOURCES fuzz_scene.cpp LIBRARIES ladderflow_simulation)

# The io plugin's readers compiled in once, so no plugin is loaded per input.
add_library(ladderflow_fuzz_io STATIC ${_io}/cloud_file.cpp ${_io}/pcd_header_check.cpp ${_io}/ply_file.cpp ${_io}/mesh_file.cpp)
target_include_directories(ladderflow_fuzz_io PUBLIC ${_io} ${PCL_INCLUDE_DIRS})
target_compile_definitions(ladderflow_fuzz_io PUBLIC ${PCL_DEFINITIONS})
target_link_libraries(ladderflow_fuzz_io PUBLIC ladderflow_framework ${PCL_LIBRARIES})
foreach(format pcd ply)
  ladderflow_add_fuzzer(fuzz_${format} EXTENSION .${format} SOURCES fuzz_cloud.cpp LIBRARIES ladderflow_fuzz_io)
endforeach()
foreach(format stl obj)
  ladderflow_add_fuzzer(fuzz_${format} EXTENSION .${format} SOURCES fuzz_mesh.cpp LIBRARIES ladderflow_fuzz_io)
endforeach()
