find_package(GTest REQUIRED)
include(GoogleTest)

# heli_add_test(<name> SOURCES ... LIBS ...): one GoogleTest executable per unit; the ctest name
# carries its level and area, e.g. unit.control.eso or integration.sim.paper.
# Under AddressSanitizer, Fast DDS 2.9.1 itself trips new-delete-type-mismatch when a
# participant is deleted (a sized delete in eprosima::fastrtps::rtps::RTPSReader::~RTPSReader,
# inside libfastrtps.so, not our code). Each DDS test folder calls this at its end to turn
# that one check off for its own tests only.
# Under ThreadSanitizer the same folders get tests/tsan.supp (reports inside the uninstrumented
# libfastrtps, see that file).
# heli_dds_sanitizer_env([TEST ...]): the folder's tests, or only the tests named.
function(heli_dds_sanitizer_env)
  if(ARGN)
    set(dir_tests ${ARGN})
  else()
    get_property(dir_tests DIRECTORY PROPERTY TESTS)
  endif()
  if(NOT dir_tests)
    return()
  endif()
  if(HELI_SANITIZER MATCHES "address")
    set_property(TEST ${dir_tests} APPEND PROPERTY ENVIRONMENT
                 "ASAN_OPTIONS=new_delete_type_mismatch=0")
  elseif(HELI_SANITIZER MATCHES "thread")
    set_property(TEST ${dir_tests} APPEND PROPERTY ENVIRONMENT
                 "TSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/tsan.supp")
  endif()
endfunction()

# Header-only helpers shared by the tests (tests/support/: child processes, /dev/shm listing).
set(HELI_TEST_SUPPORT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/support)

# One precompiled header for every test executable: GoogleTest, nlohmann-json, spdlog, Eigen and
# the standard headers most tests include are parsed once per build instead of once per test
# (their parsing was most of a small test's compile time). Every test gets the same libraries'
# usage requirements and definitions as this target, so the one header is valid for all.
set(HELI_TEST_COMMON_LIBS GTest::gtest nlohmann_json::nlohmann_json spdlog::spdlog Eigen3::Eigen)
set(HELI_TEST_DEFINITIONS HELI_DEPLOY_DIR="${HELI_DEPLOY_DIR}" HELI_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
add_library(heli_test_pch STATIC ${HELI_TEST_SUPPORT_DIR}/precompiled.cpp)
target_link_libraries(heli_test_pch PRIVATE ${HELI_TEST_COMMON_LIBS})
target_compile_definitions(heli_test_pch PRIVATE ${HELI_TEST_DEFINITIONS})
# Test code is compiled at -O1 whatever the build type (the libraries and programs under test
# keep theirs): -O3 on GoogleTest's macros costs compile time and buys the suite nothing.
set(HELI_TEST_OPTIMISATION -O1)
target_compile_options(heli_test_pch PRIVATE ${HELI_TEST_OPTIMISATION})
target_precompile_headers(heli_test_pch PRIVATE
  <gtest/gtest.h> <nlohmann/json.hpp> <spdlog/spdlog.h> <Eigen/Dense>
  <algorithm> <chrono> <cmath> <cstdint> <filesystem> <fstream> <functional> <limits> <map>
  <memory> <optional> <set> <sstream> <stdexcept> <string> <thread> <vector>)
heli_target_warnings(heli_test_pch)

function(heli_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  string(REPLACE "." "_" exe "test_${name}")
  add_executable(${exe} ${T_SOURCES})
  target_link_libraries(${exe} PRIVATE ${T_LIBS} ${HELI_TEST_COMMON_LIBS} GTest::gtest_main)
  target_include_directories(${exe} PRIVATE ${HELI_TEST_SUPPORT_DIR})
  target_compile_definitions(${exe} PRIVATE ${HELI_TEST_DEFINITIONS})
  target_compile_options(${exe} PRIVATE ${HELI_TEST_OPTIMISATION})
  target_precompile_headers(${exe} REUSE_FROM heli_test_pch)
  heli_target_warnings(${exe})
  set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${exe} --gtest_color=no)
  set_tests_properties(${name} PROPERTIES TIMEOUT 600 LABELS "${name}")
endfunction()

# heli_add_unit_tests(<area> UNITS <unit>... LIBS ...): unit.<area>.<unit> from test_<unit>.cpp
# for each unit, all linked to the same libraries.
function(heli_add_unit_tests area)
  cmake_parse_arguments(U "" "" "UNITS;LIBS" ${ARGN})
  foreach(unit ${U_UNITS})
    heli_add_test(unit.${area}.${unit} SOURCES test_${unit}.cpp LIBS ${U_LIBS})
  endforeach()
endfunction()

add_subdirectory(unit/util)
add_subdirectory(unit/math)
add_subdirectory(unit/model)
add_subdirectory(unit/linear_hover)
add_subdirectory(unit/control)
add_subdirectory(unit/sensors)
add_subdirectory(unit/metrics)
add_subdirectory(unit/probe)
add_subdirectory(unit/scenario)
add_subdirectory(unit/config)
add_subdirectory(unit/report)
add_subdirectory(unit/run)
add_subdirectory(unit/sim)
add_subdirectory(unit/study)
add_subdirectory(integration)
add_subdirectory(integration/study)  # heli-study on a tiny plan: every reported number from its runs
if(HELI_BUILD_SERVICES)
  add_subdirectory(unit/dds)         # heli_dds: conversions, profiles (Fast DDS)
  add_subdirectory(unit/runtime)     # heli_runtime: loop statistics, pacer, logging, options
  add_subdirectory(unit/launch)      # heli-launch: its live line
  add_subdirectory(integration/dds)  # two-process publish/subscribe on udp_loopback and shm
  add_subdirectory(integration/distributed)  # heli-launch runs vs heli-sim
  add_subdirectory(integration/security)  # DDS-Security: intruders refused, insecure runs exposed
  add_subdirectory(service)          # service binaries: smoke tests (heartbeat, SIGTERM, /dev/shm)
  add_subdirectory(integration/bench)  # heli-bench --quick: structure and sanity of its report
  add_subdirectory(deploy)  # compose files: validated by docker-compose, profiles they name
endif()
add_subdirectory(bench)  # heli-microbench runs once (with the benchmarks); heli-bench's scripts
add_subdirectory(package)  # cmake --install, and a project outside the tree built against it

# One .clang-format for the whole tree, enforced.
add_test(NAME lint.clang_format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lint/check_format.sh)
