# The session: a graph loaded and configured once and run on many scans,
# and the result file. Shared by the CLI and the Python module (so built
# position-independent).
add_library(ladderflow_session STATIC session.cpp result_json.cpp)
target_include_directories(ladderflow_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ladderflow_session PUBLIC ladderflow_framework nlohmann_json::nlohmann_json)
set_target_properties(ladderflow_session PROPERTIES POSITION_INDEPENDENT_CODE ON)
