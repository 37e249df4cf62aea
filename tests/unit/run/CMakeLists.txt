# The run's roles, configured from the shipped paper scenario (loaded with heli_config).
foreach(unit timing plant_stage sensor_stage controller_stage reference_stage)
  heli_add_test(unit.run.${unit} SOURCES test_${unit}.cpp LIBS heli_run heli_config)
endforeach()
