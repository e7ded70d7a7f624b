target_sources(rig PRIVATE
  src/sim/airsat_model.cpp
  src/sim/airsat_plant.cpp
  src/sim/airsat_run.cpp
  src/sim/gains.cpp
  src/sim/nozzle.cpp
  src/sim/reference.cpp
  src/sim/run_summary.cpp
  src/sim/scenario.cpp
  src/sim/sensors.cpp
  src/sim/valve.cpp)
