rig_add_unit_tests(ota
  ${CMAKE_CURRENT_LIST_DIR}/sha256_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image_file_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ota_update_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ota_transfer_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pipelined_push_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ota_fetch_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/board_update_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/joint_self_test_test.cpp)
# the NIST vectors beside the tests; the host hal (emulated flash, libsodium verifier)
target_compile_definitions(unit_ota PRIVATE RIG_OTA_FIXTURES="${CMAKE_CURRENT_LIST_DIR}")
target_link_libraries(unit_ota PRIVATE rigfw_joint rigfw_host)
target_link_libraries(unit_ota PRIVATE PkgConfig::SODIUM)
