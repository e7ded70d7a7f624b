# bus: the round trip of a binary ping to the emulated robot's main board (bench/bus-roundtrip.sh)
add_executable(bench-link-roundtrip ${CMAKE_CURRENT_LIST_DIR}/link_roundtrip.cpp)
target_link_libraries(bench-link-roundtrip PRIVATE rig)
set_target_properties(bench-link-roundtrip PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
