# Unit tests of heli_control: one executable per unit.
heli_add_test(unit.control.han SOURCES test_han.cpp LIBS heli_control)
heli_add_test(unit.control.td SOURCES test_td.cpp LIBS heli_control)
heli_add_test(unit.control.eso SOURCES test_eso.cpp LIBS heli_control)
heli_add_test(unit.control.nlsef SOURCES test_nlsef.cpp LIBS heli_control)
heli_add_test(unit.control.adrc_channel SOURCES test_adrc_channel.cpp LIBS heli_control)
heli_add_test(unit.control.adrc SOURCES test_adrc.cpp LIBS heli_control heli_alloc_counter)
heli_add_test(unit.control.presets SOURCES test_presets.cpp LIBS heli_control)
heli_add_test(unit.control.cascaded_pid SOURCES test_cascaded_pid.cpp LIBS heli_control heli_alloc_counter)
