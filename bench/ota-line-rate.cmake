# ota: the pipelined chunk push to one joint board over an emulated 115200-baud UART (bench/ota-line-rate.sh)
add_executable(bench-ota-line-rate ${CMAKE_CURRENT_LIST_DIR}/ota_line_rate.cpp)
target_link_libraries(bench-ota-line-rate PRIVATE rig rigfw_joint rigfw_hip rigfw_host PkgConfig::SODIUM)
set_target_properties(bench-ota-line-rate PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
