# The scan simulator: scenes, ray casting, the spinning laser, the
# parametric ladder and its CAD mesh. No PCL: files are written through the
# io plugin by the CLI.
add_library(ladderflow_simulation STATIC
  ladder_geometry.cpp
  scene.cpp
  ray_caster.cpp
  laser_scanner.cpp
  random_scenes.cpp)
target_include_directories(ladderflow_simulation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ladderflow_simulation PUBLIC ladderflow_framework yaml-cpp)
