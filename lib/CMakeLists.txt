# One shared library, librig; each module lists its own sources in src/<module>/sources.cmake.
configure_file(include/rig/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/rig/version.hpp @ONLY)

add_library(rig SHARED)
target_include_directories(rig PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(rig
  PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json CLI11::CLI11 rig_firmware_core
  PRIVATE Boost::boost PkgConfig::CAIRO)
target_compile_definitions(rig PRIVATE
  RIG_SOURCE_SHARE_DIR="${CMAKE_SOURCE_DIR}/share/rig"
  RIG_INSTALL_SHARE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/rig")
set_target_properties(rig PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS rig LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

foreach(module io traj control kin sim plot bus ota)
  include(src/${module}/sources.cmake OPTIONAL)
endforeach()
