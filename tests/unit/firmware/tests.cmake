rig_add_unit_tests(firmware
  ${CMAKE_CURRENT_LIST_DIR}/board_state_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/command_line_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lqi_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/valve_pwm_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/motor_command_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mahony_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/airsat_app_test.cpp)
