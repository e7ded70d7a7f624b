rig_add_unit_tests(bushost
  ${CMAKE_CURRENT_LIST_DIR}/transport_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/port_name_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bus_send_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/text_script_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/airsat_link_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/link_client_test.cpp)
# the linked-run test runs sim-run airsat in-process with the sim tests' helpers
target_compile_definitions(unit_bushost PRIVATE RIG_SIM_FIXTURES="${CMAKE_SOURCE_DIR}/tests/unit/sim/fixtures")
