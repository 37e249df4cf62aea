# unit.model.*: one test executable per heli_model unit.
heli_add_test(unit.model.params SOURCES test_params.cpp LIBS heli_model)
heli_add_test(unit.model.forces SOURCES test_forces.cpp LIBS heli_model)
heli_add_test(unit.model.dynamics SOURCES test_dynamics.cpp LIBS heli_model)
heli_add_test(unit.model.trim SOURCES test_trim.cpp LIBS heli_model)
heli_add_test(unit.model.plant SOURCES test_plant.cpp LIBS heli_model)
heli_add_test(unit.model.disturbance SOURCES test_disturbance.cpp LIBS heli_model)
