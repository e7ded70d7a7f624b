# cmake -P script behind the firmware.joint.ota-image test (firmware/CMakeLists.txt): the joint app
# built for the Nano 33 IoT's Cortex-M0+ and linked for the primary OTA slot (joint_slot.ld,
# vector_table.cpp), its flash use checked against the slot and its RAM use against the SAMD21's
# 32 KiB, then the raw binary packed by ota-push into the image an update carries, and inspected;
# then installed on the emulated robot over the bus and over WiFi (push_check.sh).
# Inputs: GXX, NM, OBJCOPY, OTA_PUSH, FIRMWARE_DIR, GENERATED_DIR (the generated headers), OUT_DIR.
file(MAKE_DIRECTORY ${OUT_DIR})
set(here ${FIRMWARE_DIR}/joint/ota)
set(flags -mcpu=cortex-m0plus -mthumb -mfloat-abi=soft -std=c++20 -Os -fno-exceptions -fno-rtti -fno-threadsafe-statics
  -ffunction-sections -fdata-sections -Wall -Wextra -Wpedantic -Werror
  -I${FIRMWARE_DIR}/core -I${FIRMWARE_DIR}/hal -I${FIRMWARE_DIR} -I${GENERATED_DIR})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " line "${ARGN}")
    message(FATAL_ERROR "failed: ${line}\n${out}${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

# the app (the same main as the link check) with the slot's vector table and linker script
run(${GXX} ${flags} ${FIRMWARE_DIR}/joint/link_check.cpp ${here}/vector_table.cpp -T ${here}/joint_slot.ld -nostartfiles
  --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections -Wl,-Map=${OUT_DIR}/joint.map -o ${OUT_DIR}/joint.elf)
run(${NM} -C ${OUT_DIR}/joint.elf)
set(symbols "\n${run_output}")

# a symbol's address from nm's table
function(address_of name out)
  string(REGEX MATCH "\n([0-9a-f]+) [A-Za-z] ${name}\n" m "${symbols}")
  if(NOT m)
    message(FATAL_ERROR "the joint image has no symbol ${name}")
  endif()
  math(EXPR v "0x${CMAKE_MATCH_1}" OUTPUT_FORMAT DECIMAL)
  set(${out} ${v} PARENT_SCOPE)
endfunction()

address_of(joint_vectors vectors)
address_of(joint_image_end image_end)
address_of(joint_bss_end bss_end)
if(NOT vectors EQUAL 8448)
  message(FATAL_ERROR "the vector table is at ${vectors}; expected 0x2100, the primary slot (0x2000) after the 256-byte image header")
endif()
# the app and its bus end are in the image (a member of App<float>, tick may be inlined into main;
# the bus handler's virtual handle() cannot be)
foreach(member "joint::App<float>::[a-z_]+" "joint::JointLink<float>::handle")
  string(REGEX MATCH "\n[0-9a-f]+ [TWt] ${member}\\(" found "${symbols}")
  if(NOT found)
    message(FATAL_ERROR "the joint image holds no ${member}: no app was linked")
  endif()
endforeach()

run(${OBJCOPY} -O binary ${OUT_DIR}/joint.elf ${OUT_DIR}/joint.bin)
file(SIZE ${OUT_DIR}/joint.bin bin_bytes)
math(EXPR flash_bytes "${image_end} - 8448")
math(EXPR ram_bytes "${bss_end} - 0x20000000 + 2048")
math(EXPR slot_payload_bytes "0x1E000 - 256")
if(NOT bin_bytes EQUAL flash_bytes)
  message(FATAL_ERROR "joint.bin is ${bin_bytes} bytes; the linker placed ${flash_bytes} in the slot")
endif()
if(flash_bytes GREATER slot_payload_bytes)
  message(FATAL_ERROR "the joint app takes ${flash_bytes} bytes of flash; its slot holds ${slot_payload_bytes}")
endif()
if(ram_bytes GREATER 32768)
  message(FATAL_ERROR "the joint app takes ${ram_bytes} bytes of RAM (data, bss, 2 KiB stack); the SAMD21 has 32768")
endif()

# the image an update carries, and its check
run(${OTA_PUSH} pack ${OUT_DIR}/joint.bin --board joint --version 1.0.0 -o ${OUT_DIR}/joint-1.0.0.rigimg)
run(${OTA_PUSH} inspect ${OUT_DIR}/joint-1.0.0.rigimg)
string(FIND "${run_output}" "payload bytes   ${bin_bytes}\n" at)
if(at EQUAL -1)
  message(FATAL_ERROR "ota-push inspect does not report the binary's ${bin_bytes} bytes:\n${run_output}")
endif()
# the real image over the air on the emulated robot, both ways
get_filename_component(bin_dir ${OTA_PUSH} DIRECTORY)
run(bash ${here}/push_check.sh ${bin_dir} ${OUT_DIR})
math(EXPR flash_pct "100 * ${flash_bytes} / ${slot_payload_bytes}")
math(EXPR ram_pct "100 * ${ram_bytes} / 32768")
message(STATUS "joint app for the OTA slot: ${flash_bytes} bytes of flash (${flash_pct} % of the slot's ${slot_payload_bytes}), "
  "${ram_bytes} bytes of RAM with the stack (${ram_pct} % of 32768); image joint-1.0.0.rigimg packed and inspected; as 1.1.0 installed on the emulated robot over the bus and over WiFi")
