# `cmake --install build --prefix P`: the evocpg program, the robot model, configs and plotting
# scripts under share/evocpg (where the program finds them, core/data), bash completion, and for
# programs of one's own the libraries, their headers and a CMake package:
#   find_package(evocpg)  ->  evocpg::cli, evocpg::run, evocpg::sim, evocpg::core, ...
# Components: `runtime` (what a worker host needs) and `development`.
include(CMakePackageConfigHelpers)

set(evocpg_libraries
  evocpg_warnings evocpg_fp evocpg_eval evocpg_data evocpg_json evocpg_optimize evocpg_config
  evocpg_store
  evocpg_cpg evocpg_sim evocpg_objectives evocpg_qea
  evocpg_optimizers evocpg_run evocpg_experiments evocpg_cli)
if(TARGET evocpg_dds)
  list(APPEND evocpg_libraries evocpg_dds_wire evocpg_dds)
endif()

# The core layers as one target, for a program that only reads configs and run stores.
add_library(evocpg_core INTERFACE)
target_link_libraries(evocpg_core INTERFACE evocpg_eval evocpg_data evocpg_json evocpg_optimize
                                            evocpg_config evocpg_store)
list(APPEND evocpg_libraries evocpg_core)

# The same names in the build tree as installed, so a program builds alike both ways.
foreach(library IN LISTS evocpg_libraries)
  string(REGEX REPLACE "^evocpg_" "" exported ${library})
  set_target_properties(${library} PROPERTIES EXPORT_NAME ${exported})
  add_library(evocpg::${exported} ALIAS ${library})
endforeach()

install(TARGETS ${evocpg_libraries} EXPORT evocpgTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
install(DIRECTORY core cpg sim objectives qea optimizers run experiments
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/evocpg COMPONENT development
        FILES_MATCHING PATTERN "*.hpp" PATTERN "models" EXCLUDE PATTERN "figures" EXCLUDE)
if(TARGET evocpg_dds)
  # The wire types idlc generates, included by core/dds/samples.hpp.
  install(FILES ${PROJECT_BINARY_DIR}/core/dds/evocpg.h
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/evocpg COMPONENT development)
endif()

set(evocpg_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/evocpg)
install(EXPORT evocpgTargets NAMESPACE evocpg:: DESTINATION ${evocpg_cmake_dir}
        COMPONENT development)
if(TARGET evocpg_dds)
  set(EVOCPG_WITH_DDS ON)
else()
  set(EVOCPG_WITH_DDS OFF)
endif()
configure_package_config_file(cmake/evocpgConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/evocpgConfig.cmake
                              INSTALL_DESTINATION ${evocpg_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/evocpgConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/evocpgConfig.cmake
              ${PROJECT_BINARY_DIR}/evocpgConfigVersion.cmake
              cmake/evocpg_find_mujoco.cmake
        DESTINATION ${evocpg_cmake_dir} COMPONENT development)
# The build tree is the same package (find_package(evocpg) with -DCMAKE_PREFIX_PATH=build):
# beside its evocpgConfig.cmake, the targets as built here and the module the config includes.
export(EXPORT evocpgTargets NAMESPACE evocpg:: FILE ${PROJECT_BINARY_DIR}/evocpgTargets.cmake)
configure_file(cmake/evocpg_find_mujoco.cmake ${PROJECT_BINARY_DIR}/evocpg_find_mujoco.cmake
               COPYONLY)

install(TARGETS evocpg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS evocpg_pagmo LIBRARY DESTINATION ${EVOCPG_MODULE_SUBDIR} COMPONENT runtime)
install(DIRECTORY configs DESTINATION ${CMAKE_INSTALL_DATADIR}/evocpg COMPONENT runtime)
install(FILES sim/models/hsr_ix.urdf DESTINATION ${CMAKE_INSTALL_DATADIR}/evocpg/sim/models
        COMPONENT runtime)
# Executable as in the repository: evocpg runs them by their #! line (report, experiments).
install(DIRECTORY scripts/ DESTINATION ${CMAKE_INSTALL_DATADIR}/evocpg/scripts
        COMPONENT runtime USE_SOURCE_PERMISSIONS FILES_MATCHING PATTERN "*.py")
install(FILES scripts/evocpg-completion.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME evocpg
        COMPONENT runtime)
install(FILES README.md docs/design.md docs/config.md DESTINATION ${CMAKE_INSTALL_DOCDIR}
        COMPONENT runtime)
install(FILES experiments/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} RENAME experiments.md
        COMPONENT runtime)
