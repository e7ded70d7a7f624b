rig_add_unit_tests(control
  ${CMAKE_CURRENT_LIST_DIR}/riccati_benchmarks_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/riccati_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/design_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/zoh_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lti_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lyapunov_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/place_test.cpp)
