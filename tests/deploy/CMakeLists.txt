# deploy.*: the deployment files. deploy.compose_config validates the compose files with
# docker-compose (no container engine needed) and checks what they start and with which DDS
# profile.
add_test(NAME deploy.compose_config
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compose_config_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(deploy.compose_config PROPERTIES TIMEOUT 120 LABELS "deploy.compose_config")

# deploy.run: ./deploy/run.sh on this build folder: its output ends with the results table, the
# table equals summary.json, the exit code is the run's; --help and refused arguments. Under a
# sanitizer too (HELI_BUILD_DIR is this build's folder).
add_test(NAME deploy.run
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_table_test.sh ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/deploy.run)
set_tests_properties(deploy.run PROPERTIES TIMEOUT 600 LABELS "deploy.run"
                                           RESOURCE_LOCK heli_dev_shm)
heli_dds_sanitizer_env(deploy.run)

# heli_engine_test(<name> <script> <timeout [s]> [RELEASE_ONLY]): a deploy test that runs the
# services for real (root: containers, network namespaces) with this build's binaries, in
# ${CMAKE_BINARY_DIR}/<name>. Serial: they run realtime loops or take the CPU from the
# timing-sensitive realtime tests. RELEASE_ONLY: left out of a sanitizer build (its programs
# would need the sanitizer's runtime libraries inside a container image).
function(heli_engine_test name script timeout)
  if(HELI_SANITIZER AND "RELEASE_ONLY" IN_LIST ARGN)
    return()
  endif()
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${CMAKE_SOURCE_DIR}
                                ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} RUN_SERIAL TRUE LABELS "${name}")
  heli_dds_sanitizer_env(${name})
endfunction()

# deploy.compose_run: the compose deployment run for real (podman + docker-compose): a base image
# by debootstrap (cached in podman's store), deploy/Dockerfile's prebuilt stage with this build's
# binaries, the paper scenario to completion in four containers, the report checked against a
# local lockstep run, `down -v`. Cold (debootstrap) a few minutes, warm ~40 s.
heli_engine_test(deploy.compose_run compose_run_test.sh 1500 RELEASE_ONLY)

# deploy.multihost: the four services in four network namespaces joined by a bridge (in a fifth),
# DDS over UDP with the lan profile of deploy/dds/make_lan_profiles.sh: lockstep (identical to a
# local run), the Discovery Server, realtime, realtime over a lossy controller link, no RTPS out
# of any interface but lo. ~1 min (~1.5 min under AddressSanitizer).
heli_engine_test(deploy.multihost multihost_test.sh 900)
