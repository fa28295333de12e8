add_subdirectory(simulation)
add_subdirectory(evaluation)
add_subdirectory(ladderflow)
