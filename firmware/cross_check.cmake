# cmake -P script behind the firmware.cross.<cpu> tests (see CMakeLists.txt beside it).
# Inputs: GXX, NM, CPU, FIRMWARE_DIR, GENERATED_DIR (the generated headers), OUT_DIR, HEADERS (include names, '|'-separated), APPS (board
# folders with a link_check.cpp, '|'-separated).
file(MAKE_DIRECTORY ${OUT_DIR})
string(REPLACE "|" ";" headers "${HEADERS}")
string(REPLACE "|" ";" apps "${APPS}")

set(flags -mcpu=${CPU} -mthumb -std=c++20 -Os -fno-exceptions -fno-rtti -fno-threadsafe-statics
  -ffunction-sections -fdata-sections -Wall -Wextra -Wpedantic -Werror
  -I${FIRMWARE_DIR}/core -I${FIRMWARE_DIR}/hal -I${FIRMWARE_DIR} -I${GENERATED_DIR})
if(CPU STREQUAL "cortex-m7")
  list(APPEND flags -mfloat-abi=hard -mfpu=fpv5-d16)
else()
  list(APPEND flags -mfloat-abi=soft)
endif()

# every header on its own, twice: each must be self-contained and guarded
foreach(h IN LISTS headers)
  string(MAKE_C_IDENTIFIER ${h} name)
  file(WRITE ${OUT_DIR}/header_${name}.cpp "#include \"${h}\"\n#include \"${h}\"\n")
  execute_process(COMMAND ${GXX} ${flags} -c ${OUT_DIR}/header_${name}.cpp -o ${OUT_DIR}/header_${name}.o
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${h} does not compile for ${CPU}:\n${err}")
  endif()
endforeach()

set(forbidden "malloc" "_malloc_r" "calloc" "realloc" "operator new" "operator delete" "__cxa_throw"
  "__cxa_allocate_exception" "__gxx_personality" "_Unwind_" "typeinfo for")
list(LENGTH headers header_count)
if(header_count EQUAL 0 OR NOT apps)
  message(FATAL_ERROR "nothing to check: no headers or no apps were given")
endif()

# every app, linked, and its image searched
foreach(app IN LISTS apps)
  execute_process(COMMAND ${GXX} ${flags} ${FIRMWARE_DIR}/${app}/link_check.cpp -o ${OUT_DIR}/${app}.elf
    --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections -Wl,-Map=${OUT_DIR}/${app}.map
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the ${app} app does not link for ${CPU}:\n${err}")
  endif()
  execute_process(COMMAND ${NM} -C ${OUT_DIR}/${app}.elf OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nm failed on ${OUT_DIR}/${app}.elf")
  endif()
  foreach(f IN LISTS forbidden)
    string(FIND "${symbols}" "${f}" at)
    if(NOT at EQUAL -1)
      string(REGEX MATCH "[^\n]*${f}[^\n]*" line "${symbols}")
      message(FATAL_ERROR "the ${app} image for ${CPU} references '${f}' (${line}): board code must not need a heap, exceptions or RTTI")
    endif()
  endforeach()
  # the app's own code is in the image, not only the runtime's: a member of App<float>, or the
  # vtable of a board class (its bus handler), as -Os may inline the app's every member into main
  string(REGEX MATCH "\n[0-9a-f]+ [TWt] [a-z]+::App<float>::[a-z_]+\\([^\n]*\n" member "\n${symbols}")
  string(REGEX MATCH "\n[0-9a-f]+ [VRDWdr] vtable for [a-z]+::[A-Za-z]+<float>\n" handler "\n${symbols}")
  if(NOT member AND NOT handler)
    message(FATAL_ERROR "the ${app} image for ${CPU} holds no member of App<float> and no board class's vtable: the link check linked no app")
  endif()
endforeach()
string(REPLACE ";" ", " app_names "${apps}")
message(STATUS "${CPU}: ${header_count} headers compile; apps ${app_names} link without heap, exceptions or RTTI")
