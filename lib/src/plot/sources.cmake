target_sources(rig PRIVATE
  src/plot/font.cpp
  src/plot/axis.cpp
  src/plot/units.cpp
  src/plot/decimate.cpp
  src/plot/figure.cpp
  src/plot/label_rows.cpp
  src/plot/layout.cpp
  src/plot/legend.cpp
  src/plot/text.cpp
  src/plot/render.cpp
  src/plot/preview.cpp
  src/plot/log_read.cpp
  src/plot/log_figure.cpp
  src/plot/log_plot.cpp)
