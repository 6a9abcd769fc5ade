# `cmake --install`: public headers, libgaitapp_core, the gaitapp executable and the
# CMake package (gaitappConfig.cmake) that plugin projects find with find_package(gaitapp).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(GAITAPP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/gaitapp)
# The plugin API version, read from core/common/registry.h so that there is one source.
file(STRINGS ${PROJECT_SOURCE_DIR}/core/common/registry.h _api REGEX "kPluginApiVersion = [0-9]+")
string(REGEX REPLACE ".*= ([0-9]+).*" "\\1" GAITAPP_PLUGIN_API_VERSION "${_api}")

set_target_properties(gaitapp_core PROPERTIES EXPORT_NAME core)
# libgaitapp_core.so.0.1 -> .so.0.1.0: before 1.0 a minor release may change the ABI.
set_target_properties(gaitapp_core PROPERTIES VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
set_target_properties(gaitapp_simbody PROPERTIES EXPORT_NAME simbody)
set_target_properties(gaitapp PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS gaitapp_core gaitapp_simbody EXPORT gaitappTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS gaitapp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The libraries gaitapp loads at run time beside libgaitapp_core (app/main.cpp,
# core/plugin/module_loader.h).
set_target_properties(gaitapp_commands PROPERTIES INSTALL_RPATH "$ORIGIN")
install(TARGETS gaitapp_commands gaitapp_report gaitapp_optimize LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
if(TARGET gaitapp_mpi)
  install(TARGETS gaitapp_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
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
# The bundled model and the example studies: <prefix>/share/gaitapp/{models,examples}, where
# an installed gaitapp finds them (bundledDataFolder, core/study/study_spec.cpp).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/examples
  DESTINATION ${CMAKE_INSTALL_DATADIR}/gaitapp)
# The licence (docs/license.md).
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/NOTICE DESTINATION ${CMAKE_INSTALL_DOCDIR})
# `man gaitapp`: made from the --help texts of the built executable (cmake/make_man.cmake).
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/gaitapp.1
  COMMAND ${CMAKE_COMMAND} -DGAITAPP=$<TARGET_FILE:gaitapp> -DOUT=${PROJECT_BINARY_DIR}/gaitapp.1
          -P ${PROJECT_SOURCE_DIR}/cmake/make_man.cmake
  DEPENDS gaitapp ${PROJECT_SOURCE_DIR}/cmake/make_man.cmake VERBATIM)
add_custom_target(gaitapp_man ALL DEPENDS ${PROJECT_BINARY_DIR}/gaitapp.1)
install(FILES ${PROJECT_BINARY_DIR}/gaitapp.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
