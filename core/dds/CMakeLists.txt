# Distributed evaluation over Cyclone DDS: wire types, the master-side evaluator and the
# worker loop. Optional: without cyclonedds-dev the rest of evocpg builds unchanged.
find_package(CycloneDDS QUIET)
if(NOT CycloneDDS_FOUND)
  message(STATUS "CycloneDDS not found: evocpg is built without the dds evaluator")
  return()
endif()

# DDS Security: the certificates and signed documents of `evocpg security`, and the checks of
# them before Cyclone's plugins (linked against the same OpenSSL 3) read them.
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)

# idlc generates C; the generated file is compiled as C, everything else stays C++.
enable_language(C)

idlc_generate(TARGET evocpg_dds_types FILES evocpg.idl WARNINGS no-implicit-extensibility)
# idlc's target hands its generated source to every consumer; compiling it once here keeps
# the type descriptors defined once in any binary that links evocpg_dds.
add_library(evocpg_dds_wire STATIC)
# The generated sources are compiled into this library, so the package, installed or in the
# build tree, has no target of idlc's.
get_target_property(evocpg_dds_generated evocpg_dds_types INTERFACE_SOURCES)
target_sources(evocpg_dds_wire PRIVATE ${evocpg_dds_generated})
target_link_libraries(evocpg_dds_wire PUBLIC CycloneDDS::ddsc)
target_include_directories(evocpg_dds_wire PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/evocpg>)
add_dependencies(evocpg_dds_wire evocpg_dds_types_generate)

# Two builds may only share a run when they compute alike: same sources, compiler and CPU
# architecture (README, Distributed evaluation). The id is fixed when CMake configures the build.
set(EVOCPG_BUILD_ID
    "evocpg-${EVOCPG_PACKAGE_VERSION}-${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION}-${CMAKE_SYSTEM_PROCESSOR}")

add_library(evocpg_dds
  batch_accounting.cpp
  cyclone_config.cpp
  cyclone_log.cpp
  dds_evaluator.cpp
  dds_event.cpp
  dds_pool.cpp
  discovery_report.cpp
  entity.cpp
  local_worker_processes.cpp
  openssl_handles.cpp
  protocol.cpp
  referee.cpp
  samples.cpp
  security_authority.cpp
  security_check.cpp
  security_config.cpp
  security_documents.cpp
  security_layout.cpp
  task_losses.cpp
  task_scheduler.cpp
  qos.cpp
  verification.cpp
  waitset.cpp
  dds_worker.cpp
)
target_include_directories(evocpg_dds PUBLIC ${EVOCPG_INCLUDE_ROOT})
target_compile_definitions(evocpg_dds PRIVATE EVOCPG_BUILD_ID="${EVOCPG_BUILD_ID}")
target_link_libraries(evocpg_dds
  PUBLIC evocpg_config evocpg_eval evocpg_dds_wire
  PRIVATE fmt::fmt spdlog::spdlog OpenSSL::Crypto ${CMAKE_DL_LIBS}
  PRIVATE evocpg_warnings evocpg_fp)
