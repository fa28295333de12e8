add_executable(ladderflow
  main.cpp
  command_line.cpp
  graph_session.cpp
  result_json.cpp
  command_run.cpp
  command_validate.cpp
  command_plugins.cpp
  command_dot.cpp)
target_link_libraries(ladderflow PRIVATE ladderflow_framework nlohmann_json::nlohmann_json)
