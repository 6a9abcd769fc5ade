# `gaitapp` is a small launcher (app/main.cpp + app/help.cpp) that links no gaitapp library;
# the commands are libgaitapp_commands.so (the rest of app/, the builtin plugins and
# gaitapp_core), dlopen'ed when a command runs. The report library and the MPI sweep are loaded
# at run time in turn by the commands that need them (core/plugin/module_loader.h), so all of
# them are built with gaitapp.
file(GLOB GAITAPP_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM GAITAPP_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(gaitapp_commands SHARED ${GAITAPP_APP_SOURCES})
target_link_libraries(gaitapp_commands PRIVATE gaitapp_builtins gaitapp_core)
set_target_properties(gaitapp_commands PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/core)
# --version is answered here too: the launcher compiles core/common/version.cpp itself.
add_executable(gaitapp main.cpp help.cpp ${PROJECT_SOURCE_DIR}/core/common/version.cpp)
include(${PROJECT_SOURCE_DIR}/cmake/version.cmake)
target_include_directories(gaitapp PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(gaitapp PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(gaitapp PROPERTIES BUILD_RPATH "${PROJECT_BINARY_DIR}/core")
add_dependencies(gaitapp gaitapp_commands gaitapp_report gaitapp_optimize)
if(TARGET gaitapp_mpi)
  add_dependencies(gaitapp gaitapp_mpi)
endif()
