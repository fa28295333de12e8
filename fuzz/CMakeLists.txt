# libFuzzer targets for what reads files from outside: graphs, scenes,
# clouds and meshes. Built with clang only (LADDERFLOW_FUZZ=ON, see
# docs/reliability.md); cmake/Sanitizers.cmake instruments the project's
# code for coverage, these executables add libFuzzer's main.
# The io plugin links no PCL io (so no VTK, no MPI) since its own readers:
# only pcl_common and FLANN, for a bare-points model's normals
# (plugins/io/mesh_file.cpp compiles PCL's NormalEstimation from templates).
find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree)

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

# The io plugin's readers linked in, so no plugin is loaded per input: the
# very objects libladderflow_io.so is made of (plugins/CMakeLists.txt,
# ladderflow_io_files), so that no list of sources here can fall behind
# the plugin's; they link what the plugin links for them.
add_library(ladderflow_fuzz_io STATIC $<TARGET_OBJECTS:ladderflow_io_files>)
target_include_directories(ladderflow_fuzz_io PUBLIC ${_io})
target_link_libraries(ladderflow_fuzz_io PUBLIC ladderflow_framework Boost::boost ${PCL_COMMON_LIBRARIES} FLANN::FLANN)
foreach(format pcd ply)
  ladderflow_add_fuzzer(fuzz_${format} EXTENSION .${format} SOURCES fuzz_cloud.cpp LIBRARIES ladderflow_fuzz_io)
endforeach()
foreach(format stl obj)
  ladderflow_add_fuzzer(fuzz_${format} EXTENSION .${format} SOURCES fuzz_mesh.cpp LIBRARIES ladderflow_fuzz_io)
endforeach()
