# libFuzzer targets (doc/design.md, Tests): one file per input the tools or the boards take from
# outside, each with a seed corpus (corpus/NAME/) and a dictionary (dict/NAME.dict). Built in the
# sanitizer tree (RIG_SANITIZE, clang): the library is already instrumented there, so a target
# costs only its own file. CTest fuzz.NAME runs the corpus, then fuzzes a few seconds
# (run_smoke.sh); bench/fuzz.sh runs them long.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "RIG_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()
# the sanitizers' runtime is what every other program's coverage counters link against
if(NOT RIG_SANITIZE)
  message(FATAL_ERROR "RIG_FUZZ needs RIG_SANITIZE=ON")
endif()
set(RIG_FUZZ_SECONDS 5 CACHE STRING "seconds each fuzz.NAME smoke test fuzzes after its corpus")

# rig_add_fuzz_target(NAME [LIBRARIES...]): fuzz/NAME.cpp linked with libFuzzer's driver, and its
# smoke test
function(rig_add_fuzz_target name)
  set(target fuzz_${name})
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(${target} PRIVATE rig rigfw_host ${ARGN})
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/firmware)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_test(NAME fuzz.${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_smoke.sh $<TARGET_FILE:${target}> ${CMAKE_CURRENT_SOURCE_DIR} ${name}
            ${CMAKE_BINARY_DIR}/fuzz ${RIG_FUZZ_SECONDS})
  set_tests_properties(fuzz.${name} PROPERTIES ENVIRONMENT "RIG_SHARE=${CMAKE_SOURCE_DIR}/share/rig")
endfunction()

rig_add_fuzz_target(csv_reader)
rig_add_fuzz_target(json_documents)
rig_add_fuzz_target(cobs)
rig_add_fuzz_target(frame_decoder)
rig_add_fuzz_target(bus_script)
rig_add_fuzz_target(ota_image)
# the joint board's update, with its hal on the host (the emulated flash, libsodium's verifier)
rig_add_fuzz_target(ota_update rigfw_joint PkgConfig::SODIUM)
# a joint board on its leg bus: its link end, parameters, update and app (the same hal)
rig_add_fuzz_target(joint_link rigfw_joint PkgConfig::SODIUM)
