# What is installed, alone: `cmake --install` with the example built against it, and the
# Debian package. Label `install`: they install the Release tree, so the checking builds
# (whose programs need their sanitizer runtimes) leave them out.
if(EVOCPG_SANITIZE OR NOT TARGET evocpg_dds OR NOT EVOCPG_EXAMPLES)
  return()
endif()
foreach(mode install package)
  add_test(NAME installed_evocpg_${mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installed_evocpg_test.sh ${mode}
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(installed_evocpg_${mode} PROPERTIES LABELS install TIMEOUT 600)
endforeach()
