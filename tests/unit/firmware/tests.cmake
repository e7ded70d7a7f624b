rig_add_unit_tests(firmware
  ${CMAKE_CURRENT_LIST_DIR}/board_state_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/command_line_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lqi_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/valve_pwm_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/motor_command_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mahony_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/airsat_app_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/absolute_angle_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/joint_control_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/joint_app_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stored_record_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/wheel_leg_kinematics_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/path_tracker_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pose_tracker_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hip_steering_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/leg_messages_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mainboard_app_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hip_app_test.cpp)
# the board apps on the host hal (rig keeps rigfw_host to itself)
target_link_libraries(unit_firmware PRIVATE rigfw_airsat rigfw_joint rigfw_mainboard rigfw_hip rigfw_host PkgConfig::SODIUM)
# the bus's wire layer (firmware/core: frames, COBS, CRC-32C, ids, receive window, text lines,
# parameter store) and its golden vectors
target_sources(unit_firmware PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/crc32c_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cobs_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/frame_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/frame_errors_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/message_ids_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/seq_window_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/link_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bus_golden_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/airsat_text_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/param_store_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/joint_link_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hip_link_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/leg_bus_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/main_board_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/timed_stream_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/telemetry_record_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ota_bus_test.cpp)
target_compile_definitions(unit_firmware PRIVATE RIG_BUS_VECTORS="${CMAKE_SOURCE_DIR}/tests/data/bus"
  RIG_SOURCE_SHARE="${CMAKE_SOURCE_DIR}/share/rig")
