# Strict warnings for our own targets only; generated code (IDL) does not call this.
function(heli_target_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
    # -Wnull-dereference is left out: GCC 12 reports false positives inside libstdc++ streams at -O3.
    -Wdouble-promotion)
  if(HELI_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
