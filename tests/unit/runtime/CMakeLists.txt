# Unit tests of heli_runtime (HELI_BUILD_SERVICES=ON only: it links Fast DDS through heli_dds).
# One executable per unit; none creates a DDS participant, so none needs a domain id.
heli_add_unit_tests(runtime LIBS heli_runtime
                    UNITS loop_stats pacer logging options stats single_writer
                          interleaved_drain)

heli_dds_sanitizer_env()
