
heli_add_test(unit.config.yaml_reader SOURCES test_yaml_reader.cpp LIBS heli_config)
# unit.config.yaml_source: UTF-8 and duplicate-key checks every loader runs (load_file).
heli_add_test(unit.config.yaml_source SOURCES test_yaml_source.cpp LIBS heli_config)
heli_add_test(unit.config.scenario_yaml SOURCES test_scenario_yaml.cpp LIBS heli_config)
# unit.config.sensors_yaml: sensor file loader (owner: sensors).
heli_add_test(unit.config.sensors_yaml SOURCES test_sensors_yaml.cpp LIBS heli_config)
# unit.config.control_yaml: ADRC preset loader (owner: control).
heli_add_test(unit.config.control_yaml SOURCES test_control_yaml.cpp LIBS heli_config)

# unit.config.model_yaml: helicopter parameter loader and the shipped X-Cell 60 file.
heli_add_test(unit.config.model_yaml SOURCES test_model_yaml.cpp LIBS heli_config)
# unit.config.linear_hover_yaml: the independent linear hover model's file, cross-checked
# against the nonlinear model's hover linearisation.
heli_add_test(unit.config.linear_hover_yaml SOURCES test_linear_hover_yaml.cpp LIBS heli_config)
