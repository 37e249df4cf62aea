# HELI_SANITIZER="address;undefined" or "thread": applied to every target in the tree,
# so libraries, tools and tests are all instrumented alike.
if(HELI_SANITIZER)
  string(REPLACE ";" "," _heli_san "${HELI_SANITIZER}")
  if(_heli_san MATCHES "thread" AND _heli_san MATCHES "address")
    message(FATAL_ERROR "HELI_SANITIZER: 'thread' cannot be combined with 'address' (got '${HELI_SANITIZER}')")
  endif()
  add_compile_options(-fsanitize=${_heli_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_heli_san})
  message(STATUS "heli: sanitizers enabled: ${_heli_san}")
endif()
