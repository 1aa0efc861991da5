# tests of sim/ are added here

# The URDF conformance test runs urdfdom's own checker when it is installed.
find_program(EVOCPG_CHECK_URDF check_urdf)
if(NOT EVOCPG_CHECK_URDF)
  set(EVOCPG_CHECK_URDF "")
endif()

evocpg_add_test(sim_robot_model_test SOURCES robot_model_test.cpp LIBS evocpg_sim)
target_compile_definitions(sim_robot_model_test PRIVATE
                           EVOCPG_CHECK_URDF_PROGRAM="${EVOCPG_CHECK_URDF}")
evocpg_add_test(sim_leg_ik_test SOURCES leg_ik_test.cpp LIBS evocpg_sim)
evocpg_add_test(sim_world_test SOURCES world_test.cpp LIBS evocpg_sim)

evocpg_add_test(sim_walk_test SOURCES walk_test.cpp LIBS evocpg_sim LABEL integration)
evocpg_add_test(sim_mujoco_world_test SOURCES mujoco_world_test.cpp LIBS evocpg_sim)
