# The portable firmware (doc/design.md, The portable core): header-only, compiled into lib (software in
# the loop) and, as a test, with arm-none-eabi-g++ for the boards.
#   rigfw_core    what any board uses: firmware/core (rigfw/) and the generic hal (righal/)
#   rigfw_airsat  the Airsat board: its modules, its hal and the app (firmware/airsat)
#   rigfw_joint   the wheel-legged robot's non-rigid joint board (firmware/joint)
#   rigfw_mainboard  the wheel-legged robot's main board: odometry, path tracker, leg references (firmware/mainboard)
#   rigfw_hip     the wheel-legged robot's hip/wheel board: hip position and wheel speed PIDs (firmware/hip)
#   rigfw_host    the host implementation of the hal (firmware/host), for lib and the tests only
# installed under include/rig/firmware, beside lib's headers, which name them
set(rigfw_install_dir ${CMAKE_INSTALL_INCLUDEDIR}/rig/firmware)
add_library(rigfw_core INTERFACE)
target_include_directories(rigfw_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core> $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/hal>
  $<INSTALL_INTERFACE:${rigfw_install_dir}/core> $<INSTALL_INTERFACE:${rigfw_install_dir}/hal>)

# a board's parameter description, share/rig/<board>-params.json, as the C++ it compiles
# (cmake/ParamLayout.cmake), in generated/<board>/param_layout.hpp
include(${CMAKE_SOURCE_DIR}/cmake/ParamLayout.cmake)
set(rigfw_generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
rig_param_layout(${CMAKE_SOURCE_DIR}/share/rig/joint-params.json ${rigfw_generated_dir}/joint/param_layout.hpp joint)
rig_param_layout(${CMAKE_SOURCE_DIR}/share/rig/hip-params.json ${rigfw_generated_dir}/hip/param_layout.hpp hip)

# the boards' headers are named from this folder: "airsat/airsat_app.hpp", "joint/joint_app.hpp"
set(rigfw_boards airsat joint mainboard hip)
foreach(board IN LISTS rigfw_boards)
  add_library(rigfw_${board} INTERFACE)
  target_include_directories(rigfw_${board} INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<BUILD_INTERFACE:${rigfw_generated_dir}> $<INSTALL_INTERFACE:${rigfw_install_dir}>)
  target_link_libraries(rigfw_${board} INTERFACE rigfw_core)
endforeach()

add_library(rigfw_host INTERFACE)
target_include_directories(rigfw_host INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/host>
  $<INSTALL_INTERFACE:${rigfw_install_dir}/host>)
target_link_libraries(rigfw_host INTERFACE rigfw_airsat)

# installed with lib (rig::rig names the board code it runs in the loop)
set(rigfw_targets rigfw_core rigfw_host)
foreach(board IN LISTS rigfw_boards)
  list(APPEND rigfw_targets rigfw_${board})
endforeach()
install(TARGETS ${rigfw_targets} EXPORT rigTargets)
install(DIRECTORY core hal host ${rigfw_boards} DESTINATION ${rigfw_install_dir} FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${rigfw_generated_dir}/ DESTINATION ${rigfw_install_dir} FILES_MATCHING PATTERN "*.hpp")

# Cross-compile check, one CTest per board CPU (Teensy 4.1: cortex-m7; Nano 33 IoT: cortex-m0plus).
# Every core, hal and board header is compiled on its own, and every board's app is linked
# (<board>/link_check.cpp) with newlib-nano, -fno-exceptions and -fno-rtti; each linked image's
# symbol table must then hold no allocator (malloc, operator new), no exception machinery
# (__cxa_throw, unwinder) and no typeinfo. Checking the linked image, after --gc-sections, is the
# direct test of "no heap": it catches a call hidden in any inline function, which compiler flags
# alone cannot. Every app is linked for both CPUs, whichever board carries it today.
find_program(RIG_ARM_GXX arm-none-eabi-g++)
find_program(RIG_ARM_NM arm-none-eabi-nm)
# (once per suite run: the sanitizer build compiles the same boards with the same cross compiler)
if(RIG_TESTS AND RIG_ARM_GXX AND RIG_ARM_NM AND NOT RIG_SANITIZE)
  # headers by the name they are included as: "rigfw/pid.hpp", "righal/clock.hpp", "joint/joint_app.hpp"
  file(GLOB core_headers CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/core ${CMAKE_CURRENT_SOURCE_DIR}/core/rigfw/*.hpp)
  file(GLOB hal_headers CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/hal ${CMAKE_CURRENT_SOURCE_DIR}/hal/righal/*.hpp)
  set(rigfw_headers ${core_headers} ${hal_headers})
  foreach(board IN LISTS rigfw_boards)
    file(GLOB_RECURSE board_headers CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${board}/*.hpp)
    list(APPEND rigfw_headers ${board_headers})
  endforeach()
  string(REPLACE ";" "|" rigfw_header_list "${rigfw_headers}")
  string(REPLACE ";" "|" rigfw_board_list "${rigfw_boards}")
  foreach(cpu cortex-m7 cortex-m0plus)
    add_test(NAME firmware.cross.${cpu}
      COMMAND ${CMAKE_COMMAND} -DGXX=${RIG_ARM_GXX} -DNM=${RIG_ARM_NM} -DCPU=${cpu}
        -DFIRMWARE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DGENERATED_DIR=${rigfw_generated_dir} -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/cross-${cpu}
        "-DHEADERS=${rigfw_header_list}" "-DAPPS=${rigfw_board_list}"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/cross_check.cmake)
  endforeach()
endif()

# The joint board's OTA payload (firmware/joint/ota): the joint app linked for the primary slot with
# its own linker script and vector table, its size checked against the slot and its RAM against the
# SAMD21's 32 KiB, then packed and inspected by ota-push.
find_program(RIG_ARM_OBJCOPY arm-none-eabi-objcopy)
if(RIG_TESTS AND RIG_ARM_GXX AND RIG_ARM_NM AND RIG_ARM_OBJCOPY)
  add_test(NAME firmware.joint.ota-image
    COMMAND ${CMAKE_COMMAND} -DGXX=${RIG_ARM_GXX} -DNM=${RIG_ARM_NM} -DOBJCOPY=${RIG_ARM_OBJCOPY}
      -DOTA_PUSH=$<TARGET_FILE:ota-push> -DFIRMWARE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DGENERATED_DIR=${rigfw_generated_dir}
      -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/joint-ota -P ${CMAKE_CURRENT_SOURCE_DIR}/joint/ota/image_check.cmake)
endif()
