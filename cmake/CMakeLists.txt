# cmake/: the add_roopl_program() function, and the installation of roopc and the runtime with
# a CMake package configuration so other projects can find_package(roopl CONFIG).
include(${CMAKE_CURRENT_SOURCE_DIR}/RooplFunctions.cmake)
include(CMakePackageConfigHelpers)

set(ROOPL_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/roopl)
set(export_targets "")
foreach(t roopc roopl_rt roopl_unit roopl_graph)
  if(TARGET ${t})
    list(APPEND export_targets ${t})
  endif()
endforeach()
if(TARGET roopc AND NOT TARGET roopl::roopc)
  add_executable(roopl::roopc ALIAS roopc)
endif()

if(TARGET roopl_rt)
  set_target_properties(roopl_rt PROPERTIES EXPORT_NAME runtime)
endif()
if(export_targets)
  install(TARGETS ${export_targets} EXPORT rooplTargets
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT rooplTargets NAMESPACE roopl:: DESTINATION ${ROOPL_CMAKE_INSTALL_DIR})
endif()
configure_package_config_file(roopl-config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/roopl-config.cmake
  INSTALL_DESTINATION ${ROOPL_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/roopl-config-version.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/roopl-config.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/roopl-config-version.cmake
  RooplFunctions.cmake
  DESTINATION ${ROOPL_CMAKE_INSTALL_DIR})
