# Helicopter ADRC attitude control: libraries under common/, services under services/.
cmake_minimum_required(VERSION 3.22)
project(heli_adrc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HELI_BUILD_SERVICES "Build the DDS services (needs Fast DDS); OFF = pure libraries and heli-sim" ON)
option(HELI_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HELI_BUILD_BENCHMARKS "Build the Google Benchmark microbenchmarks" ON)
option(HELI_WARNINGS_AS_ERRORS "Treat warnings as errors on our own targets" ON)
set(HELI_SANITIZER "" CACHE STRING "Sanitizers: empty, 'address;undefined' or 'thread'")
option(HELI_FUZZ "Build the libFuzzer targets (tests/fuzz/; needs clang, own build folder)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(HeliWarnings)
include(HeliSanitizers)
if(HELI_FUZZ)
  include(HeliFuzz)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# GNU gold (in binutils, always present with the compiler) links the ~190 executables about 4x
# faster than the default BFD linker (heli-supervisor: 0.24 s against 0.95 s).
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=gold HELI_HAVE_GOLD)
if(HELI_HAVE_GOLD)
  add_link_options(-fuse-ld=gold)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 CONFIG QUIET)
if(NOT CLI11_FOUND)
  # Debian's libcli11-dev ships the headers; its CMake package is optional.
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${CLI11_INCLUDE_DIR})
endif()

# Source-tree locations the tools and tests need at run time.
set(HELI_DEPLOY_DIR ${CMAKE_CURRENT_SOURCE_DIR}/deploy)

if(HELI_BUILD_SERVICES)
  # Fast DDS 2.9.1 / Fast CDR 1.0 / fastddsgen 2.3 as Debian 12 ships them (the 2.x API).
  find_package(fastcdr REQUIRED)
  find_package(fastrtps 2.9 REQUIRED)
  find_package(Threads REQUIRED)
  include(HeliIdl)
  add_subdirectory(idl)  # heli_idl: the DDS message types, generated into the build tree
  # DDS-Security material (certificates, keys, signed governance and permissions) that every
  # participant of the runs and tests reads: made once, kept across builds (make_pki.sh is
  # idempotent and says so only when it makes something).
  set(HELI_SECURITY_DIR ${CMAKE_BINARY_DIR}/security)
  add_custom_target(heli_security_material ALL
    COMMAND ${HELI_DEPLOY_DIR}/security/make_pki.sh ${HELI_SECURITY_DIR}
    COMMENT "DDS-Security material in ${HELI_SECURITY_DIR}"
    VERBATIM)
endif()

include(GNUInstallDirs)  # CMAKE_INSTALL_INCLUDEDIR in the libraries' install interface
add_subdirectory(common)
add_subdirectory(services)
include(HeliInstall)  # cmake --install: the DDS-free libraries as the CMake package heli-adrc

# heli_apps: what ./deploy/run.sh builds, the programs a run needs and nothing else (the tests
# and benchmarks are built by ./tests/run.sh or by name: `cmake --build build --target heli-bench`).
add_custom_target(heli_apps)
add_dependencies(heli_apps heli-sim)
if(HELI_BUILD_SERVICES)
  add_dependencies(heli_apps heli-plant heli-plant-linear heli-sensors heli-controller
                   heli-supervisor heli-launch heli_security_material)
endif()

if(HELI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HELI_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
