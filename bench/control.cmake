# control: in-process timing of the thesis's LQI design (bench/lqi-gains.sh)
add_executable(bench-lqi-design ${CMAKE_CURRENT_LIST_DIR}/lqi_design.cpp)
target_link_libraries(bench-lqi-design PRIVATE rig_cli rig)
