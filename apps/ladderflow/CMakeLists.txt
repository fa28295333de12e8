find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_executable(ladderflow
  main.cpp
  process_memory.cpp
  command_line.cpp
  command_run.cpp
  command_validate.cpp
  command_plugins.cpp
  command_dot.cpp
  scan_output.cpp
  command_simulate.cpp
  command_random_scenes.cpp
  command_ladder_model.cpp
  command_eval.cpp
  eval_records.cpp
  eval_summary.cpp
  command_track.cpp
  stop_request.cpp
  command_render.cpp)
target_link_libraries(ladderflow PRIVATE ladderflow_session ladderflow_framework ladderflow_simulation ladderflow_evaluation
  nlohmann_json::nlohmann_json PkgConfig::CAIRO)

# eval --report: its pictures (cairo) and report.md, and the scene facts the
# runs are broken down by; a library of its own, which the tests link too.
add_library(ladderflow_eval_report STATIC eval_report.cpp eval_plots.cpp eval_scene_facts.cpp)
target_include_directories(ladderflow_eval_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ladderflow_eval_report PUBLIC ladderflow_framework nlohmann_json::nlohmann_json PkgConfig::CAIRO
  PRIVATE Eigen3::Eigen)
target_link_libraries(ladderflow PRIVATE ladderflow_eval_report)
