# Service tests (HELI_BUILD_SERVICES=ON only): start the service binaries as child processes.
# DDS domain ids: 130 plant smoke, 131 sensors smoke, 132 controller smoke, 133/134 loop
# lockstep/realtime, 135 controller failsafe, 140-149 the supervisor's tests. Every DDS test
# takes the heli_dev_shm resource lock: the /dev/shm before/after comparison must not see
# another DDS test's files.
heli_add_test(service.loop_smoke SOURCES test_loop_service_smoke.cpp LIBS heli_runtime)
target_include_directories(test_service_loop_smoke PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(test_service_loop_smoke heli-plant heli-sensors heli-controller)
set_tests_properties(service.loop_smoke PROPERTIES RESOURCE_LOCK heli_dev_shm)

# The three loop services against heli-sim's closed loop, this test as supervisor: lockstep
# (domain 133, bit-identical) and realtime (domain 134, completion only).
heli_add_test(service.loop SOURCES test_loop.cpp LIBS heli_runtime heli_config)
target_include_directories(test_service_loop PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(test_service_loop heli-plant heli-sensors heli-controller)
set_tests_properties(service.loop PROPERTIES RESOURCE_LOCK heli_dev_shm)
# The controller's realtime failsafe: hold trim without samples, fly again after (domain 135).
heli_add_test(service.controller.failsafe SOURCES test_controller_failsafe.cpp LIBS heli_runtime)
target_include_directories(test_service_controller_failsafe PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(test_service_controller_failsafe heli-controller)
set_tests_properties(service.controller.failsafe PROPERTIES RESOURCE_LOCK heli_dev_shm)

# heli-supervisor alone (service.supervisor.smoke).
include(${CMAKE_CURRENT_SOURCE_DIR}/supervisor.cmake)

# The tests' own participants use the build's DDS-Security material, as the services do.
foreach(t test_service_loop_smoke test_service_loop test_service_controller_failsafe)
  target_compile_definitions(${t} PRIVATE HELI_SECURITY_DIR="${HELI_SECURITY_DIR}")
  add_dependencies(${t} heli_security_material)
endforeach()

# ASan: the Fast DDS 2.9.1 sized-delete mismatch is turned off for this folder's tests only.
heli_dds_sanitizer_env()
