# Scoring estimates against ground truth (ladderflow eval and the tests).
add_library(ladderflow_evaluation STATIC pose_metrics.cpp)
target_include_directories(ladderflow_evaluation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ladderflow_evaluation PUBLIC Eigen3::Eigen)
