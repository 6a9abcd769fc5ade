# `cmake --install`: public headers, libgaitapp_core, the gaitapp executable and the
# CMake package (gaitappConfig.cmake) that plugin projects find with find_package(gaitapp).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(GAITAPP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/gaitapp)
# The plugin API version, read from core/common/registry.h so that there is one source.
file(STRINGS ${PROJECT_SOURCE_DIR}/core/common/registry.h _api REGEX "kPluginApiVersion = [0-9]+")
string(REGEX REPLACE ".*= ([0-9]+).*" "\\1" GAITAPP_PLUGIN_API_VERSION "${_api}")

set_target_properties(gaitapp_core PROPERTIES EXPORT_NAME core)
set_target_properties(gaitapp_simbody PROPERTIES EXPORT_NAME simbody)
set_target_properties(gaitapp PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS gaitapp_core gaitapp_simbody EXPORT gaitappTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS gaitapp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Headers keep their source layout under include/gaitapp (core/common/registry.h, ...).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gaitapp/core
  FILES_MATCHING PATTERN "*.h")
install(EXPORT gaitappTargets NAMESPACE gaitapp:: DESTINATION ${GAITAPP_CMAKE_DIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/gaitappConfig.cmake.in
  ${PROJECT_BINARY_DIR}/gaitappConfig.cmake INSTALL_DESTINATION ${GAITAPP_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/gaitappConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/gaitappConfig.cmake ${PROJECT_BINARY_DIR}/gaitappConfigVersion.cmake
  DESTINATION ${GAITAPP_CMAKE_DIR})
# The licence (docs/license.md).
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/NOTICE DESTINATION ${CMAKE_INSTALL_DOCDIR})
