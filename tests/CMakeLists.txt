find_package(GTest REQUIRED)
include(GoogleTest)

# heli_add_test(<name> SOURCES ... LIBS ...): one GoogleTest executable per unit; the ctest name
# carries its level and area, e.g. unit.control.eso or integration.sim.paper.
function(heli_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  string(REPLACE "." "_" exe "test_${name}")
  add_executable(${exe} ${T_SOURCES})
  target_link_libraries(${exe} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${exe} PRIVATE HELI_DEPLOY_DIR="${HELI_DEPLOY_DIR}"
                                            HELI_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  heli_target_warnings(${exe})
  set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${exe} --gtest_color=no)
  set_tests_properties(${name} PROPERTIES TIMEOUT 600 LABELS "${name}")
endfunction()

# Counting global allocator for the tests that prove a loop allocates nothing.
add_library(heli_test_counting_allocator STATIC support/counting_allocator.cpp)
target_include_directories(heli_test_counting_allocator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
heli_target_warnings(heli_test_counting_allocator)

add_subdirectory(unit/math)
add_subdirectory(unit/model)
add_subdirectory(unit/control)
add_subdirectory(unit/sensors)
add_subdirectory(unit/metrics)
add_subdirectory(unit/scenario)
add_subdirectory(unit/config)
add_subdirectory(unit/sim)
add_subdirectory(integration)
if(HELI_BUILD_SERVICES)
  add_subdirectory(unit/dds)         # heli_dds: conversions, profiles (Fast DDS)
  add_subdirectory(integration/dds)  # two-process publish/subscribe on udp_loopback and shm
endif()

# One .clang-format for the whole tree, enforced.
add_test(NAME lint.clang_format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lint/check_format.sh)
