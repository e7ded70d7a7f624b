# The portable firmware core: header-only, compiled into lib (software in the loop) and, as a
# test, with arm-none-eabi-g++ for the boards (DESIGN.md, The portable core).
add_library(rig_firmware_core INTERFACE)
target_include_directories(rig_firmware_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/core ${CMAKE_CURRENT_SOURCE_DIR}/hal)
