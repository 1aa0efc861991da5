# sim/ targets
#
# Bullet in double precision (bullet-float64): single and double builds are both
# bit-reproducible run to run, so determinism does not decide; double keeps the solver well
# conditioned with 0.05-1.4 kg links whose inertias span three orders of magnitude, and matches
# the doubles of the IK and the controllers, so nothing is rounded at the interface. The
# single-precision build is only about 10 % faster per step. Bullet stays a PRIVATE dependency:
# no public header includes it, so users never see BT_USE_DOUBLE_PRECISION (whose mismatch
# would silently break the ABI).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
# urdfdom's own XML parser, read directly only to refuse what urdfdom would misread (robot_model.cpp).
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
# The second engine (sim.engine: mujoco). Debian's libmujoco-dev ships a CMake package.
include(${PROJECT_SOURCE_DIR}/cmake/evocpg_find_mujoco.cmake)
evocpg_find_mujoco(REQUIRED)

add_library(evocpg_sim
  robot_model.cpp
  leg_ik.cpp
  world.cpp
  bullet_world.cpp
  mujoco_model.cpp
  mujoco_compiled_model.cpp
  mujoco_world.cpp
  walk.cpp
)
evocpg_fuzz_coverage(robot_model.cpp)
# Imported targets' include directories are SYSTEM, so Bullet's and urdfdom's headers do not
# trip -Werror.
target_link_libraries(evocpg_sim
  PUBLIC evocpg_cpg evocpg_eval
  PRIVATE PkgConfig::BULLET PkgConfig::URDFDOM PkgConfig::TINYXML mujoco::mujoco evocpg_warnings evocpg_fp)
