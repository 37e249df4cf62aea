add_subdirectory(sim)        # heli-sim: single-process closed-loop simulation
if(HELI_BUILD_BENCHMARKS)
  add_subdirectory(bench)    # heli-microbench: compute-part microbenchmarks
endif()
if(HELI_BUILD_SERVICES)
  # The DDS services (plant, sensors, controller, supervisor) arrive with the distributed issue.
endif()
