# `cmake --install build [--prefix DIR]`: the DDS-free libraries (the math, the model, the
# controllers, the sensors, scenarios, metrics, a run's roles and the YAML loaders), their
# headers and a CMake package, so that another project can
#   find_package(heli-adrc REQUIRED)
#   target_link_libraries(app PRIVATE heli::control)   # or heli::config, heli::model, ...
# Nothing of Fast DDS: the services stay in this tree.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Library target -> exported name (heli_control -> heli::control).
set(HELI_EXPORTED_LIBRARIES util math model linear_hover control sensors scenario metrics run
                            config)
set(_heli_targets "")
foreach(lib IN LISTS HELI_EXPORTED_LIBRARIES)
  set_target_properties(heli_${lib} PROPERTIES EXPORT_NAME ${lib})
  list(APPEND _heli_targets heli_${lib})
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/common/${lib}/include/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(TARGETS ${_heli_targets} EXPORT heli-adrcTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(_heli_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/heli-adrc)
install(EXPORT heli-adrcTargets NAMESPACE heli:: DESTINATION ${_heli_cmake_dir})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/heli-adrcConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/heli-adrcConfig.cmake
                              INSTALL_DESTINATION ${_heli_cmake_dir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/heli-adrcConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/heli-adrcConfig.cmake
              ${CMAKE_BINARY_DIR}/heli-adrcConfigVersion.cmake
        DESTINATION ${_heli_cmake_dir})
# The presets, helicopter, sensor and scenario files the loaders resolve names against
# (heli::config finds them through HELI_DEPLOY_DIR, or the source tree it was built in).
install(DIRECTORY ${CMAKE_SOURCE_DIR}/deploy/config ${CMAKE_SOURCE_DIR}/deploy/scenarios
        DESTINATION ${CMAKE_INSTALL_DATADIR}/heli-adrc)
