add_subdirectory(cli)        # heli_cli: logger and progress bar of the offline tools
add_subdirectory(sim)        # heli-sim: single-process closed-loop simulation
add_subdirectory(study)      # heli-study: the control study and its report
if(HELI_BUILD_BENCHMARKS)
  add_subdirectory(bench)    # heli-microbench: compute-part microbenchmarks
endif()
if(HELI_BUILD_SERVICES)
  # The DDS services (plant, sensors, controller, supervisor) arrive with the distributed issue.
  add_subdirectory(plant)       # heli-plant
  add_subdirectory(plant_linear)  # heli-plant-linear: independent plant proving the HIL contract
  add_subdirectory(sensors)     # heli-sensors
  add_subdirectory(controller)  # heli-controller
  add_subdirectory(supervisor)  # heli-supervisor: lifecycle, failsafe watch, recorder
  add_subdirectory(launch)      # heli-launch: starts the four services, collects exit codes
  add_subdirectory(latency_bench)  # heli-bench: latency benchmarks and their raw baselines
endif()
