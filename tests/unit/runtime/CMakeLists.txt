# Unit tests of heli_runtime (HELI_BUILD_SERVICES=ON only: it links Fast DDS through heli_dds).
# One executable per unit; none creates a DDS participant, so none needs a domain id.
heli_add_test(unit.runtime.loop_stats SOURCES test_loop_stats.cpp LIBS heli_runtime)
heli_add_test(unit.runtime.pacer SOURCES test_pacer.cpp LIBS heli_runtime)
heli_add_test(unit.runtime.logging SOURCES test_logging.cpp LIBS heli_runtime)
heli_add_test(unit.runtime.options SOURCES test_options.cpp LIBS heli_runtime)
heli_add_test(unit.runtime.stats SOURCES test_stats.cpp LIBS heli_runtime)
heli_add_test(unit.runtime.single_writer SOURCES test_single_writer.cpp LIBS heli_runtime)

heli_dds_sanitizer_env()
