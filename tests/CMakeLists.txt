include(GoogleTest)

# evocpg_add_test(NAME SOURCES... LIBS... [LABEL label] [TIMEOUT seconds] [THREADED]) — one GoogleTest binary,
# each TEST a ctest case carrying the label (unit, integration or slow). THREADED marks tests
# of code that shares data between threads (the local evaluator's pool, the DDS master and
# worker): in a ThreadSanitizer build (EVOCPG_SANITIZE=thread) they are labelled `tsan`
# instead, and that build runs only them.
function(evocpg_add_test name)
  cmake_parse_arguments(T "THREADED" "LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_LABEL)
    set(T_LABEL unit)
  endif()
  if(T_THREADED AND EVOCPG_SANITIZE STREQUAL "thread")
    set(T_LABEL tsan)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock evocpg_warnings evocpg_fp)
  target_compile_definitions(${name} PRIVATE EVOCPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             EVOCPG_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(properties LABELS ${T_LABEL})
  if(T_TIMEOUT)
    list(APPEND properties TIMEOUT ${T_TIMEOUT})
  endif()
  gtest_discover_tests(${name} PROPERTIES ${properties} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(config)
add_subdirectory(core)
add_subdirectory(qea)
add_subdirectory(qea_baselines)
add_subdirectory(sim)
add_subdirectory(cli)
add_subdirectory(dist)
add_subdirectory(store)
if(EVOCPG_FUZZ)
  add_subdirectory(fuzz)
endif()
