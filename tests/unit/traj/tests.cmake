rig_add_unit_tests(traj
  ${CMAKE_CURRENT_LIST_DIR}/path_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/arc_length_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/polyline_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/speed_profile_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/s_curve_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/heading_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/butterworth_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sampler_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/thesis_cases_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/limits_property_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/export_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/generate_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gen_trajectory_test.cpp)
# Octave-made reference values (fixtures/make_fixtures.m)
target_compile_definitions(unit_traj PRIVATE RIG_TRAJ_FIXTURES="${CMAKE_CURRENT_LIST_DIR}/fixtures")
