# package.consumer: the installed CMake package used by a project outside the tree (see
# package_test.sh). A sanitizer build's libraries need the same instrumentation in the consumer.
set(_heli_consumer_flags "")
if(HELI_SANITIZER)
  string(REPLACE ";" "," _heli_san "${HELI_SANITIZER}")
  set(_heli_consumer_flags "-fsanitize=${_heli_san}")
endif()
add_test(NAME package.consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/package.consumer
                 "${_heli_consumer_flags}")
set_tests_properties(package.consumer PROPERTIES TIMEOUT 300 LABELS "package.consumer")
