# deploy.*: the deployment files. deploy.compose_config validates the compose files with
# docker-compose (no container engine needed) and checks what they start and with which DDS
# profile.
add_test(NAME deploy.compose_config
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compose_config_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(deploy.compose_config PROPERTIES TIMEOUT 120 LABELS "deploy.compose_config")
