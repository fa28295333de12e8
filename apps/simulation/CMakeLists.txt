# The scan simulator: scenes, ray casting, the line scanner and the
# spinning lidar, fixed ladders' mountings, the parametric ladder and its
# CAD mesh, and sequences of scans from a moving sensor. No PCL: files
# are written through the io plugin by the CLI.
add_library(ladderflow_simulation STATIC
  ladder_geometry.cpp
  scene.cpp
  scene_sensor_yaml.cpp
  scene_ladder_yaml.cpp
  scene_sequence_yaml.cpp
  sequence.cpp
  fixed_ladder.cpp
  ray_caster.cpp
  laser_scanner.cpp
  spinning_lidar.cpp
  random_scenes.cpp
  random_scenes_real.cpp
  random_sequences.cpp)
target_include_directories(ladderflow_simulation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ladderflow_simulation PUBLIC ladderflow_framework yaml-cpp)
