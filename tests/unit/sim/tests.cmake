rig_add_unit_tests(sim
  ${CMAKE_CURRENT_LIST_DIR}/physics_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/airsat_run_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/chapter7_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tank_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/input_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sensing_faults_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/reference_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_timeline_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/envelope_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_streams_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sim_run_airsat_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/loop_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/airsat_columns_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/step_response_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/joint_plant_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/joint_run_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/wheel_leg_plant_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/wheel_leg_run_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_inputs_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/summarize_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/wheel_leg_joint_loop_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/link_faults_test.cpp)
target_compile_definitions(unit_sim PRIVATE RIG_SIM_FIXTURES="${CMAKE_CURRENT_LIST_DIR}/fixtures"
  RIG_CLI_CASES="${CMAKE_SOURCE_DIR}/tests/cli")
# the stage tests reach the host hal through lib/src/sim's private headers
target_link_libraries(unit_sim PRIVATE rigfw_host)
