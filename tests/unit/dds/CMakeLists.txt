# DDS unit tests (HELI_BUILD_SERVICES=ON only). DDS domain ids: unit.dds.profiles uses 101 and
# 102, unit.dds.security 103; unit.dds.conversions creates no participant. Every DDS test has its own ids so that tests
# running in parallel never discover each other.
heli_add_test(unit.dds.conversions SOURCES test_conversions.cpp LIBS heli_dds)
# unit.dds.checked_type: the Readers' type support on payloads that do not decode (no participant).
heli_add_test(unit.dds.checked_type SOURCES test_checked_type.cpp LIBS heli_dds)
heli_add_test(unit.dds.profiles SOURCES test_profiles.cpp LIBS heli_dds)
set_tests_properties(unit.dds.profiles PROPERTIES RESOURCE_LOCK heli_dev_shm)
heli_add_test(unit.dds.thread_fault SOURCES test_thread_fault.cpp LIBS heli_dds)
# DDS-Security options and a secure participant (domain 103) from the build's material.
heli_add_test(unit.dds.security SOURCES test_security.cpp LIBS heli_dds)
target_compile_definitions(test_unit_dds_security PRIVATE HELI_SECURITY_DIR="${HELI_SECURITY_DIR}")
add_dependencies(test_unit_dds_security heli_security_material)
set_tests_properties(unit.dds.security PROPERTIES RESOURCE_LOCK heli_dev_shm)

heli_dds_sanitizer_env()
