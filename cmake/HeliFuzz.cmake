# HELI_FUZZ=ON: libFuzzer targets (tests/fuzz/) in their own clang build folder, e.g.
#   cmake -S . -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DHELI_FUZZ=ON
# Every target of that tree is compiled with coverage feedback and ASan + UBSan
# (-fsanitize=fuzzer-no-link), so the libraries a fuzzer links are instrumented; only the fuzzers
# link libFuzzer's main. Build just the fuzzers (target heli_fuzzers): the services and tests of
# that tree are not needed. The GCC build never reads this file.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HELI_FUZZ=ON needs clang (libFuzzer): configure a separate build folder "
                      "with -DCMAKE_CXX_COMPILER=clang++; got ${CMAKE_CXX_COMPILER_ID}")
endif()
if(HELI_SANITIZER)
  message(FATAL_ERROR "HELI_FUZZ=ON brings its own sanitizers; leave HELI_SANITIZER empty "
                      "(got '${HELI_SANITIZER}')")
endif()
if(NOT HELI_BUILD_SERVICES)
  message(FATAL_ERROR "HELI_FUZZ=ON needs HELI_BUILD_SERVICES=ON: the wire fuzzers use the IDL types")
endif()
# clang warns where GCC does not (e.g. -Wdouble-promotion inside std::chrono): the GCC build is
# the one that holds our code to -Werror, this tree only reports.
set(HELI_WARNINGS_AS_ERRORS OFF)
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                    -fno-omit-frame-pointer -g)
add_link_options(-fsanitize=address,undefined)
message(STATUS "heli: libFuzzer build (fuzzer-no-link, address, undefined)")
