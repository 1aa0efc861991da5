# evocpg with one more optimiser: the whole of a user's part is one_plus_lambda_es.cpp. Built
# in evocpg's tree, or on its own against an installed evocpg:
#   cmake -S examples/one_plus_lambda_es -B build-es -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.25)
project(evocpg_one_plus_lambda_es LANGUAGES CXX)
if(NOT TARGET evocpg::cli)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(evocpg REQUIRED)
endif()

add_executable(evocpg-es one_plus_lambda_es.cpp)
target_link_libraries(evocpg-es PRIVATE evocpg::cli evocpg::fp)
