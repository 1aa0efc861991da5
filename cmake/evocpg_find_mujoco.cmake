# Finds Debian's MuJoCo (libmujoco-dev) as mujoco::mujoco, for evocpg's build and for
# find_package(evocpg). Its exported target names qhull's header directory, which only
# libqhull-dev installs and no public MuJoCo header includes; a directory that does not exist
# would stop CMake's generate step, so only the ones present are kept.
macro(evocpg_find_mujoco)
  find_package(mujoco 2.2 ${ARGN})
  if(TARGET mujoco::mujoco)
    get_target_property(_evocpg_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
    set(_evocpg_mujoco_present "")
    foreach(_evocpg_directory IN LISTS _evocpg_mujoco_includes)
      if(EXISTS "${_evocpg_directory}")
        list(APPEND _evocpg_mujoco_present "${_evocpg_directory}")
      endif()
    endforeach()
    set_target_properties(mujoco::mujoco PROPERTIES
                          INTERFACE_INCLUDE_DIRECTORIES "${_evocpg_mujoco_present}")
  endif()
endmacro()
