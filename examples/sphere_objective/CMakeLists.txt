# evocpg with one more objective: the whole of a user's part is sphere_objective.cpp.
add_executable(evocpg-sphere sphere_objective.cpp)
target_link_libraries(evocpg-sphere PRIVATE evocpg_cli evocpg_warnings evocpg_fp)
