# DDS-Security against intruders (domains 170-173): heli-rogue joins runs while they fly.
add_executable(heli-rogue rogue.cpp)
target_link_libraries(heli-rogue PRIVATE heli_dds nlohmann_json::nlohmann_json CLI11::CLI11)
heli_target_warnings(heli-rogue)
set_target_properties(heli-rogue PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

heli_add_test(integration.security.rogues SOURCES test_rogues.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_integration_security_rogues PRIVATE
  HELI_TEST_BIN_DIR="${CMAKE_BINARY_DIR}/tests" HELI_SECURITY_DIR="${HELI_SECURITY_DIR}")
add_dependencies(test_integration_security_rogues heli-rogue heli-launch heli-supervisor heli-plant
                 heli-sensors heli-controller heli_security_material)
set_tests_properties(integration.security.rogues PROPERTIES RESOURCE_LOCK heli_dev_shm)

# The PKI script itself: verifiable, idempotent, owner-only keys, least privilege, issue/revoke.
add_test(NAME integration.security.make_pki
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_pki_test.sh ${HELI_DEPLOY_DIR}/security/make_pki.sh)

heli_dds_sanitizer_env()
