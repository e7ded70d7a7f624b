rig_add_unit_tests(kin
  ${CMAKE_CURRENT_LIST_DIR}/model_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/body_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/steering_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/posture_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/odometry_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/solve_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/kin_solve_test.cpp)
