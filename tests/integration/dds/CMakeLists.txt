# DDS integration tests (HELI_BUILD_SERVICES=ON only). DDS domain ids: integration.dds.pubsub
# uses 110 (udp_loopback), 111 (shm) and 112 (SIGTERM clean stop). Every DDS test takes the
# heli_dev_shm resource lock: the /dev/shm before/after comparison must not see another DDS
# test's files.
heli_add_test(integration.dds.pubsub SOURCES test_pubsub.cpp LIBS heli_dds)
set_tests_properties(integration.dds.pubsub PROPERTIES RESOURCE_LOCK heli_dev_shm)
# integration.dds.qos_status (domains 113-115): deadline misses (offered and requested),
# incompatible deadline QoS, heartbeat liveliness lost, each counted by our own listeners.
heli_add_test(integration.dds.qos_status SOURCES test_qos_status.cpp LIBS heli_dds)
set_tests_properties(integration.dds.qos_status PROPERTIES RESOURCE_LOCK heli_dev_shm)
# integration.dds.mode_handshake (domain 117): a service acknowledges mode=arm through its
# heartbeat (runtime::acknowledge_arm), the supervisor's condition for sending mode=run.
heli_add_test(integration.dds.mode_handshake SOURCES test_mode_handshake.cpp LIBS heli_runtime)
set_tests_properties(integration.dds.mode_handshake PROPERTIES RESOURCE_LOCK heli_dev_shm)

heli_dds_sanitizer_env()
