# OTA images on the host (doc/design.md, OTA): packing, checking, Ed25519 signing through libsodium
# (libsodium-dev: a well-kept implementation of RFC 8032; we write SHA-256 ourselves because the
# board needs it without libsodium).
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET GLOBAL libsodium)
target_sources(rig PRIVATE
  src/ota/signing.cpp
  src/ota/image_file.cpp
  src/ota/commands.cpp
  src/ota/bus_push.cpp
  src/ota/pipelined_push.cpp
  src/ota/image_server.cpp
  src/ota/board_slots.cpp
  src/ota/board_update.cpp
  src/ota/update_job.cpp
  src/ota/update_journal.cpp
  src/ota/slot_commands.cpp
  src/ota/progress_view.cpp
  src/ota/board_jobs.cpp)
# (PRIVATE: no header of lib names it; the unit tests that verify on the host link it themselves)
target_link_libraries(rig PRIVATE PkgConfig::SODIUM)
