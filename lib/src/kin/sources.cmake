target_sources(rig PRIVATE
  src/kin/model.cpp
  src/kin/body.cpp
  src/kin/steering.cpp
  src/kin/posture.cpp
  src/kin/odometry.cpp
  src/kin/table_io.cpp
  src/kin/solve_twist.cpp
  src/kin/solve_posture.cpp
  src/kin/solve.cpp)
