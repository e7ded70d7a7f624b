rig_add_unit_tests(control
  ${CMAKE_CURRENT_LIST_DIR}/riccati_benchmarks_test.cpp)
