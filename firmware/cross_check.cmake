# cmake -P script behind the firmware.cross.<cpu> tests (see CMakeLists.txt beside it).
# Inputs: GXX, NM, CPU, FIRMWARE_DIR, OUT_DIR, HEADERS ('|'-separated).
file(MAKE_DIRECTORY ${OUT_DIR})
string(REPLACE "|" ";" headers "${HEADERS}")

set(flags -mcpu=${CPU} -mthumb -std=c++20 -Os -fno-exceptions -fno-rtti -fno-threadsafe-statics
  -ffunction-sections -fdata-sections -Wall -Wextra -Wpedantic -Werror
  -I${FIRMWARE_DIR}/core -I${FIRMWARE_DIR}/hal -I${FIRMWARE_DIR})
if(CPU STREQUAL "cortex-m7")
  list(APPEND flags -mfloat-abi=hard -mfpu=fpv5-d16)
else()
  list(APPEND flags -mfloat-abi=soft)
endif()

# every header on its own: each must be self-contained
foreach(h IN LISTS headers)
  get_filename_component(name ${h} NAME_WE)
  file(WRITE ${OUT_DIR}/header_${name}.cpp "#include \"rigfw/${name}.hpp\"\n#include \"rigfw/${name}.hpp\"\n")
  execute_process(COMMAND ${GXX} ${flags} -c ${OUT_DIR}/header_${name}.cpp -o ${OUT_DIR}/header_${name}.o
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "rigfw/${name}.hpp does not compile for ${CPU}:\n${err}")
  endif()
endforeach()

# the app, linked
execute_process(COMMAND ${GXX} ${flags} ${FIRMWARE_DIR}/airsat/link_check.cpp -o ${OUT_DIR}/airsat.elf
  --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections -Wl,-Map=${OUT_DIR}/airsat.map
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the Airsat app does not link for ${CPU}:\n${err}")
endif()

execute_process(COMMAND ${NM} -C ${OUT_DIR}/airsat.elf OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed on ${OUT_DIR}/airsat.elf")
endif()
set(forbidden "malloc" "_malloc_r" "calloc" "realloc" "operator new" "operator delete" "__cxa_throw"
  "__cxa_allocate_exception" "__gxx_personality" "_Unwind_" "typeinfo for")
foreach(f IN LISTS forbidden)
  string(FIND "${symbols}" "${f}" at)
  if(NOT at EQUAL -1)
    string(REGEX MATCH "[^\n]*${f}[^\n]*" line "${symbols}")
    message(FATAL_ERROR "the ${CPU} image references '${f}' (${line}): the core must not need a heap, exceptions or RTTI")
  endif()
endforeach()
message(STATUS "${CPU}: ${CMAKE_CURRENT_LIST_DIR} core headers compile; app links without heap, exceptions or RTTI")
