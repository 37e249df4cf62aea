# deploy.*: the deployment files. deploy.compose_config validates the compose files with
# docker-compose (no container engine needed) and checks what they start and with which DDS
# profile.
add_test(NAME deploy.compose_config
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compose_config_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(deploy.compose_config PROPERTIES TIMEOUT 120 LABELS "deploy.compose_config")

# deploy.compose_run: the compose deployment run for real (podman + docker-compose): a base image
# by debootstrap (cached in podman's store), deploy/Dockerfile's prebuilt stage with this build's
# binaries, the paper scenario to completion in four containers, the report checked against a
# local lockstep run, `down -v`. Release suite only: a sanitizer build's binaries would need
# their runtime libraries in the image. Serial: its four containers and the local reference run
# would take the CPU from the timing-sensitive realtime tests. Cold (debootstrap) a few minutes,
# warm ~40 s.
if(NOT HELI_SANITIZER)
  add_test(NAME deploy.compose_run
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compose_run_test.sh ${CMAKE_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/compose_run)
  set_tests_properties(deploy.compose_run PROPERTIES TIMEOUT 1500 RUN_SERIAL TRUE
                                                     LABELS "deploy.compose_run")
endif()
