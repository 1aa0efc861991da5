# `cpack -G DEB` (scripts/package): evocpg_<version>_<arch>.deb, what every worker host installs
# (the program, the robot model, configs, scripts, completion), depending only on the Debian
# runtime packages of the libraries it links, as dpkg-shlibdeps finds them; and
# evocpg-dev_<version>_<arch>.deb with the libraries, headers and CMake package.
# The version carries the source revision, and it is the version the build announces to a run's
# other hosts (core/dds), so hosts with the same .deb always agree.
set(CPACK_PACKAGE_NAME evocpg)
set(CPACK_PACKAGE_VENDOR evocpg)
set(CPACK_PACKAGE_VERSION ${EVOCPG_PACKAGE_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Evolved Central Pattern Generator walking controllers, evaluated over Cyclone DDS")
set(CPACK_PACKAGE_CONTACT "evocpg maintainers")
set(CPACK_PACKAGING_INSTALL_PREFIX ${EVOCPG_PACKAGE_PREFIX})
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME evocpg)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
# The figures of `evocpg experiment`; a worker host does without.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "python3-matplotlib")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME evocpg-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
# What find_package(evocpg) finds in turn (cmake/evocpgConfig.cmake.in).
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
    "evocpg (= ${EVOCPG_PACKAGE_VERSION}), cmake, pkg-config, libeigen3-dev, libyaml-cpp-dev, libcli11-dev, libfmt-dev, libspdlog-dev, nlohmann-json3-dev, libnlopt-cxx-dev, libpagmo-dev, libsqlite3-dev, libbullet-dev, liburdfdom-dev, libtinyxml-dev, libmujoco-dev")
if(TARGET evocpg_dds)
  string(APPEND CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS ", cyclonedds-dev, libssl-dev")
endif()
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "evocpg program, robot model and configs")
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION "evocpg libraries, headers and CMake package")
include(CPack)
