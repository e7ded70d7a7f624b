cmake_minimum_required(VERSION 3.22)
project(rig VERSION 0.1.0 DESCRIPTION "command-line toolkit for robot test rigs" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "build type" FORCE)
endif()

option(RIG_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RIG_TESTS "build the test suite" ON)
option(RIG_BENCH "build the benchmarks" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# a program records only the shared libraries it calls: log-plot needs cairo and its twenty-odd
# dependencies, the other programs do not load them (each costs start-up time)
add_link_options(LINKER:--as-needed)
if(RIG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# every dependency comes from Debian's packages (see README: scripts/setup)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

include(GNUInstallDirs)
include(cmake/RigHelpers.cmake)

# programs land in one folder so tests and examples find them on PATH
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

enable_testing()
# libFuzzer targets (fuzz/): clang only, in the sanitizer tree; every object gets the fuzzer's
# coverage counters (except the functions fuzz/coverage_ignore.txt names), the targets alone link
# its driver
option(RIG_FUZZ "build the libFuzzer targets (clang, with RIG_SANITIZE)" OFF)
if(RIG_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link -fsanitize-coverage-ignorelist=${CMAKE_SOURCE_DIR}/fuzz/coverage_ignore.txt)
  add_subdirectory(fuzz)
endif()
add_subdirectory(firmware)
add_subdirectory(lib)
add_subdirectory(cli)
add_subdirectory(cmd)
add_subdirectory(man)
if(RIG_TESTS)
  add_subdirectory(tests)
endif()
if(RIG_BENCH)
  add_subdirectory(bench)
endif()

install(DIRECTORY share/rig DESTINATION ${CMAKE_INSTALL_DATADIR})
include(cmake/Package.cmake)
