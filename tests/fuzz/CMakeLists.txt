# libFuzzer targets (HELI_FUZZ=ON, clang, own build folder; see cmake/HeliFuzz.cmake and the
# README's "Fuzzing"). One target per file: the YAML loaders and the wire validation of each
# loop and lifecycle message. ctest -L fuzz runs each for HELI_FUZZ_SECONDS (environment,
# default 60) from its seed corpus; new inputs go to corpus/<target>/, crashes to
# crashes/<target>/ in this build folder.
set(HELI_FUZZ_CORPUS_DIR ${CMAKE_CURRENT_BINARY_DIR}/corpus)
set(HELI_FUZZ_CRASH_DIR ${CMAKE_CURRENT_BINARY_DIR}/crashes)
set(HELI_FUZZ_WIRE_SEED_DIR ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_custom_target(heli_fuzzers)

# heli_add_fuzzer(<name> LIBS ... SEEDS <dir>... [MAX_LEN <bytes>])
function(heli_add_fuzzer name)
  cmake_parse_arguments(F "" "MAX_LEN" "LIBS;SEEDS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE HELI_DEPLOY_DIR="${HELI_DEPLOY_DIR}")
  heli_target_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_dependencies(heli_fuzzers ${name})
  file(MAKE_DIRECTORY ${HELI_FUZZ_CORPUS_DIR}/${name} ${HELI_FUZZ_CRASH_DIR}/${name})
  set(max_len ${F_MAX_LEN})
  if(NOT max_len)
    set(max_len 4096)
  endif()
  add_test(NAME fuzz.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${name}> ${max_len}
                   ${HELI_FUZZ_CORPUS_DIR}/${name} ${HELI_FUZZ_CRASH_DIR}/${name} ${F_SEEDS})
  # 60 s of fuzzing, plus the seed corpus and start-up; a longer HELI_FUZZ_SECONDS raises it.
  set_tests_properties(fuzz.${name} PROPERTIES LABELS "fuzz" TIMEOUT 3600)
endfunction()

set(deploy ${HELI_DEPLOY_DIR})
heli_add_fuzzer(fuzz_scenario LIBS heli_config SEEDS ${deploy}/scenarios MAX_LEN 16384)
heli_add_fuzzer(fuzz_controller_preset LIBS heli_config SEEDS ${deploy}/config/controller
                MAX_LEN 16384)
heli_add_fuzzer(fuzz_helicopter LIBS heli_config SEEDS ${deploy}/config/helicopter MAX_LEN 16384)
heli_add_fuzzer(fuzz_sensors LIBS heli_config SEEDS ${deploy}/config/sensors MAX_LEN 16384)
heli_add_fuzzer(fuzz_study_plan LIBS heli_study SEEDS ${deploy}/study MAX_LEN 16384)

# The wire seeds are serialised at build time from valid samples built in code.
add_executable(make_wire_seeds make_wire_seeds.cpp)
target_link_libraries(make_wire_seeds PRIVATE heli_dds)
heli_target_warnings(make_wire_seeds)
set(wire_messages plant_state sensor_sample actuator_command attitude_reference
                  controller_telemetry heartbeat mode_command run_status)
set(wire_seed_files)
foreach(m IN LISTS wire_messages)
  list(APPEND wire_seed_files ${HELI_FUZZ_WIRE_SEED_DIR}/fuzz_wire_${m}/le.bin)
endforeach()
add_custom_command(OUTPUT ${wire_seed_files}
                   COMMAND make_wire_seeds ${HELI_FUZZ_WIRE_SEED_DIR}
                   DEPENDS make_wire_seeds
                   COMMENT "wire seed corpus")
add_custom_target(heli_fuzz_wire_seeds DEPENDS ${wire_seed_files})
add_dependencies(heli_fuzzers heli_fuzz_wire_seeds)
foreach(m IN LISTS wire_messages)
  heli_add_fuzzer(fuzz_wire_${m} LIBS heli_dds heli_config
                  SEEDS ${HELI_FUZZ_WIRE_SEED_DIR}/fuzz_wire_${m} MAX_LEN 512)
endforeach()
