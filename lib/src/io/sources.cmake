target_sources(rig PRIVATE
  src/io/error.cpp
  src/io/csv_reader.cpp
  src/io/number_text.cpp
  src/io/shortest_digits.cpp
  src/io/csv_writer.cpp
  src/io/table.cpp
  src/io/json.cpp
  src/io/provenance.cpp
  src/io/data.cpp
  src/io/json_node.cpp
  src/io/json_override.cpp
  src/io/json_writer.cpp
  src/io/files.cpp
  src/io/flag_checks.cpp
  src/io/c_header.cpp)
