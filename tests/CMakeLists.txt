include(GoogleTest)

# evocpg_add_test(NAME SOURCES... LIBS... [LABEL label]) — one GoogleTest binary, each TEST a
# ctest case carrying the label (unit, integration or slow).
function(evocpg_add_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS" ${ARGN})
  if(NOT T_LABEL)
    set(T_LABEL unit)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock evocpg_warnings evocpg_fp)
  target_compile_definitions(${name} PRIVATE EVOCPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             EVOCPG_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(config)
add_subdirectory(core)
add_subdirectory(qea)
add_subdirectory(qea_baselines)
add_subdirectory(sim)
add_subdirectory(cli)
add_subdirectory(dist)
add_subdirectory(store)
