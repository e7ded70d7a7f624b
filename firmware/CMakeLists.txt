# The portable firmware core: header-only, compiled into lib (software in the loop) and, as a
# test, with arm-none-eabi-g++ for the boards (DESIGN.md, The portable core).
add_library(rig_firmware_core INTERFACE)
target_include_directories(rig_firmware_core INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/core ${CMAKE_CURRENT_SOURCE_DIR}/hal ${CMAKE_CURRENT_SOURCE_DIR}/host
  ${CMAKE_CURRENT_SOURCE_DIR})

# Cross-compile check, one CTest per board CPU (Teensy 4.1: cortex-m7; Nano 33 IoT: cortex-m0plus).
# Every core header is compiled, and the Airsat app is linked with newlib-nano, -fno-exceptions and
# -fno-rtti; the linked image's symbol table must then hold no allocator (malloc, operator new), no
# exception machinery (__cxa_throw, unwinder) and no typeinfo. Checking the linked image, after
# --gc-sections, is the direct test of "no heap": it catches a call hidden in any inline function,
# which compiler flags alone cannot.
find_program(RIG_ARM_GXX arm-none-eabi-g++)
find_program(RIG_ARM_NM arm-none-eabi-nm)
if(RIG_TESTS AND RIG_ARM_GXX AND RIG_ARM_NM)
  file(GLOB rigfw_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/rigfw/*.hpp)
  string(REPLACE ";" "|" rigfw_header_list "${rigfw_headers}")
  foreach(cpu cortex-m7 cortex-m0plus)
    add_test(NAME firmware.cross.${cpu}
      COMMAND ${CMAKE_COMMAND} -DGXX=${RIG_ARM_GXX} -DNM=${RIG_ARM_NM} -DCPU=${cpu}
        -DFIRMWARE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/cross-${cpu}
        "-DHEADERS=${rigfw_header_list}"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/cross_check.cmake)
  endforeach()
endif()
