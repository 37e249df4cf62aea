# heli-supervisor service tests (included from tests/service/CMakeLists.txt). Domain ids 140-149
# belong to the supervisor and distributed tests: service.supervisor.smoke uses 140.
heli_add_test(service.supervisor.smoke SOURCES ${CMAKE_CURRENT_LIST_DIR}/supervisor_smoke.cpp)
add_dependencies(test_service_supervisor_smoke heli-supervisor)
set_tests_properties(service.supervisor.smoke PROPERTIES RESOURCE_LOCK heli_dev_shm)
