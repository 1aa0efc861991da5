# evocpg with one more objective: the whole of a user's part is sphere_objective.cpp. Built in
# evocpg's tree, or on its own against an installed evocpg:
#   cmake -S examples/sphere_objective -B build-sphere -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.25)
project(evocpg_sphere_objective LANGUAGES CXX)
if(NOT TARGET evocpg::cli)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(evocpg REQUIRED)
endif()

add_executable(evocpg-sphere sphere_objective.cpp)
# evocpg::fp: the objective computes under the same IEEE rules as evocpg, so that a run over
# several hosts gives what it gives on one.
target_link_libraries(evocpg-sphere PRIVATE evocpg::cli evocpg::fp)
