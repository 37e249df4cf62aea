# heli_dds: the DDS foundation of the distributed services (Fast DDS 2.9.1, the 2.x API).
# The one library that meets both the IDL types (heli_idl) and the pure libraries; those never
# link Fast DDS. Built only with HELI_BUILD_SERVICES=ON.
add_library(heli_dds STATIC
  src/conversions.cpp
  src/participant.cpp
  src/security.cpp
  src/endpoint.cpp
  src/thread_fault.cpp
  src/wait_set.cpp)
target_include_directories(heli_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(heli_dds PUBLIC heli_idl heli_util heli_math heli_model heli_sensors heli_control
                      fastrtps fastcdr Threads::Threads)
heli_target_warnings(heli_dds)
