# control: LTI models, ZOH, CARE/DARE, LQR/LQI, Bryson, pole placement, the lqi-gains commands
target_sources(rig PRIVATE
  src/control/lti.cpp
  src/control/zoh.cpp
  src/control/lyapunov.cpp
  src/control/riccati_common.cpp
  src/control/residual.cpp
  src/control/care.cpp
  src/control/dare.cpp
  src/control/lqr.cpp
  src/control/bryson.cpp
  src/control/place.cpp
  src/control/plant.cpp
  src/control/design.cpp
  src/control/board_loop.cpp
  src/control/gains_output.cpp
  src/control/gains_file.cpp
  src/control/commands.cpp)
