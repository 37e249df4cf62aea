# The run's roles, configured from the shipped paper scenario (loaded with heli_config).
heli_add_unit_tests(run LIBS heli_run heli_config
                    UNITS timing plant_stage sensor_stage controller_stage reference_stage)
