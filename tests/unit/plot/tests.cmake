rig_add_unit_tests(plot
  ${CMAKE_CURRENT_LIST_DIR}/axis_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/units_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/decimate_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/font_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/label_rows_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/preview_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/log_plot_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/log_plot_job_test.cpp)
# the PNG test reads pictures back with cairo
target_link_libraries(unit_plot PRIVATE PkgConfig::CAIRO)
