# unit.config.*: the YAML loaders (YamlNode, UTF-8 and duplicate-key checks, every file kind),
# the shipped files among their cases.
heli_add_unit_tests(config LIBS heli_config
                    UNITS yaml_reader yaml_source scenario_yaml sensors_yaml control_yaml
                          model_yaml linear_hover_yaml)
