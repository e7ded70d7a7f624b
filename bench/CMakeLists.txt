# Benchmarks (bench/README.md): programs timed side by side with a peer by bench/*.sh.
add_executable(bench-csv-cat csv_cat.cpp)
target_link_libraries(bench-csv-cat PRIVATE rig)
