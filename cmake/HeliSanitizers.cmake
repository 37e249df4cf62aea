# HELI_SANITIZER="address;undefined" or "thread": applied to every target in the tree,
# so libraries, tools and tests are all instrumented alike.
if(HELI_SANITIZER)
  string(REPLACE ";" "," _heli_san "${HELI_SANITIZER}")
  if(_heli_san MATCHES "thread" AND _heli_san MATCHES "address")
    message(FATAL_ERROR "HELI_SANITIZER: 'thread' cannot be combined with 'address' (got '${HELI_SANITIZER}')")
  endif()
  # -O1 -g1 whatever the build type: the sanitizers' own advice for readable reports, and under
  # them GCC takes about half as long at -O1 -g1 as at -O2 -g (line tables are all a report needs).
  add_compile_options(-fsanitize=${_heli_san} -fno-omit-frame-pointer -fno-sanitize-recover=all
                      -O1 -g1)
  add_link_options(-fsanitize=${_heli_san})
  message(STATUS "heli: sanitizers enabled: ${_heli_san}")
endif()
