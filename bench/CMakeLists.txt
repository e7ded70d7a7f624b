# Benchmark programs; the timing itself is done by bench/*.sh side by side with a peer.
add_executable(bench-csv-cat csv_cat.cpp)
target_link_libraries(bench-csv-cat PRIVATE rig_cli rig)
set_target_properties(bench-csv-cat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# each module may add its own bench programs in bench/<module>.cmake
file(GLOB rig_bench_modules ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f IN LISTS rig_bench_modules)
  include(${f})
endforeach()
