# Distributed runs: heli-launch starts the four service processes. Domain ids 140-149 (this
# folder and service.supervisor.smoke): integration.distributed.lockstep_paper uses 141.
heli_add_test(integration.distributed.lockstep_paper SOURCES test_lockstep_paper.cpp
              LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_integration_distributed_lockstep_paper heli-launch heli-supervisor heli-plant
                 heli-sensors heli-controller heli-sim)
set_tests_properties(integration.distributed.lockstep_paper PROPERTIES RESOURCE_LOCK heli_dev_shm)

# Faults (domains 150-159): a service SIGKILLed mid-run, bad input, a realtime run's timing.
heli_add_test(integration.distributed.faults SOURCES test_faults.cpp
              LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_integration_distributed_faults heli-launch heli-supervisor heli-plant
                 heli-sensors heli-controller)
set_tests_properties(integration.distributed.faults PROPERTIES RESOURCE_LOCK heli_dev_shm)

# No single point of failure (domains 190-199): SIGKILL of each of the five processes, SIGSTOP /
# SIGCONT of each service; what is on disk, exit codes, no survivor, no /dev/shm leftover.
heli_add_test(integration.distributed.spof SOURCES test_spof.cpp
              LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_integration_distributed_spof heli-launch heli-supervisor heli-plant
                 heli-sensors heli-controller)
set_tests_properties(integration.distributed.spof PROPERTIES RESOURCE_LOCK heli_dev_shm)

# The plant replaced (domains 142-144): heli-plant-linear with the unchanged other services.
heli_add_test(integration.distributed.hil_linear_plant SOURCES test_hil_linear_plant.cpp
              LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_integration_distributed_hil_linear_plant heli-launch heli-supervisor
                 heli-plant-linear heli-sensors heli-controller)
# RUN_SERIAL: its realtime run must follow every step, which needs the loop to get its CPU. A
# run starved by a compile beside the suite (a third of the steps without a command, 857 deadline
# misses) missed the yaw settling criterion; no other test runs beside this one.
set_tests_properties(integration.distributed.hil_linear_plant PROPERTIES RESOURCE_LOCK heli_dev_shm
                                                                       RUN_SERIAL TRUE)

# Zero heap allocations per loop iteration in every service (domains 145, 146, 168).
heli_add_test(integration.distributed.no_alloc_services SOURCES test_no_alloc_services.cpp
              LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_integration_distributed_no_alloc_services heli-launch heli-supervisor
                 heli-plant heli-sensors heli-controller)
set_tests_properties(integration.distributed.no_alloc_services PROPERTIES
                     RESOURCE_LOCK heli_dev_shm)

# Two default runs at once (the default domain 42, which no other test uses; 147 for the solo
# reference): each records its solo run.
heli_add_test(integration.distributed.isolation SOURCES test_isolation.cpp)
add_dependencies(test_integration_distributed_isolation heli-launch heli-supervisor heli-plant
                 heli-sensors heli-controller)
set_tests_properties(integration.distributed.isolation PROPERTIES RESOURCE_LOCK heli_dev_shm)

heli_dds_sanitizer_env()
