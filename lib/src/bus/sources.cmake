target_sources(rig PRIVATE
  src/bus/frame_codec.cpp
  src/bus/golden_vector.cpp)
target_sources(rig PRIVATE
  src/bus/airsat_text.cpp
  src/bus/bus_send.cpp
  src/bus/link_client.cpp
  src/bus/link_group.cpp
  src/bus/board_clients.cpp
  src/bus/board_commands.cpp
  src/bus/board_stream.cpp
  src/bus/board_target.cpp
  src/bus/port_name.cpp
  src/bus/served_port.cpp
  src/bus/telemetry_log.cpp
  src/bus/text_script.cpp
  src/bus/transport.cpp)
