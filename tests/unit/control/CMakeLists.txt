# Unit tests of heli_control: one executable per unit; the controllers' own tests also count
# every allocation of update().
heli_add_unit_tests(control LIBS heli_control UNITS han td eso nlsef adrc_channel presets)
heli_add_unit_tests(control LIBS heli_control heli_alloc_counter UNITS adrc cascaded_pid)
