add_subdirectory(simulation)
add_subdirectory(evaluation)
add_subdirectory(session)
add_subdirectory(ladderflow)
