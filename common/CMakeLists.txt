# Pure libraries: none of them links Fast DDS.
add_subdirectory(util)       # heli_util: enum name tables (header-only, no domain)
add_subdirectory(math)       # heli_math: rotations, quaternions, RK4
add_subdirectory(model)      # heli_model: helicopter parameters, forces, dynamics, trim, disturbances
add_subdirectory(linear_hover)  # heli_linear_hover: the independent linear hover model (HIL proof)
add_subdirectory(control)    # heli_control: fhan, fal, TD, ESO, NLSEF, three-channel ADRC, PID
add_subdirectory(sensors)    # heli_sensors: IMU / AHRS emulation with noise
add_subdirectory(metrics)    # heli_metrics: step metrics, RMS, percentiles
add_subdirectory(scenario)   # heli_scenario: scenario schema, reference signals
add_subdirectory(config)     # heli_config: YAML loaders for all of the above (yaml-cpp)
add_subdirectory(run)        # heli_run: a run's timing and its four roles (plant, sensors, controller, reference)
add_subdirectory(sim)        # heli_sim: the four roles in one process, and a run's summary
add_subdirectory(report)     # heli_report: CSV, summary.json and plots of a run
add_subdirectory(study)      # heli_study: controllers x scenarios x seeds, aggregated into a report
add_subdirectory(probe)      # heli_probe: loop latency channels, CPU / RSS / allocation cost
if(HELI_BUILD_SERVICES)
  add_subdirectory(dds)      # heli_dds: participant, typed writers/readers, IDL <-> library conversions
  add_subdirectory(runtime)  # heli_runtime: service CLI, logging, heartbeat, loop stats, pacer
endif()
