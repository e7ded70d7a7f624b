target_sources(rig PRIVATE
  src/sim/airsat_model.cpp
  src/sim/airsat_plant.cpp
  src/sim/airsat_columns.cpp
  src/sim/airsat_run.cpp
  src/sim/airsat_stages.cpp
  src/sim/envelope.cpp
  src/sim/gains.cpp
  src/sim/loop.cpp
  src/sim/nozzle.cpp
  src/sim/reference.cpp
  src/sim/run_streams.cpp
  src/sim/run_summary.cpp
  src/sim/run_timeline.cpp
  src/sim/scenario.cpp
  src/sim/sensors.cpp
  src/sim/valve.cpp)
