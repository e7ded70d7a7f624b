target_sources(rig PRIVATE
  src/traj/path_line_arc.cpp
  src/traj/curves.cpp
  src/traj/arc_length.cpp
  src/traj/polyline.cpp
  src/traj/profile.cpp
  src/traj/speed_profile.cpp
  src/traj/s_curve.cpp
  src/traj/heading.cpp
  src/traj/sampler.cpp
  src/traj/butterworth.cpp
  src/traj/filtfilt.cpp
  src/traj/velocity_filter.cpp
  src/traj/export.cpp
  src/traj/generate.cpp)
