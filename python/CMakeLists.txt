# The Python module (docs/python.md): `import gaitapp`, a pybind11 extension (Debian
# pybind11-dev) over gaitapp_core plus a small pure-Python package. Built when pybind11 and a
# Python interpreter are found; its pytest suite runs under ctest.
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(NOT (Python3_FOUND AND pybind11_FOUND))
  message(STATUS "gaitapp: Python module not built (needs python3-dev and pybind11-dev)")
  return()
endif()
pybind11_add_module(gaitapp_python MODULE gaitapp_module.cpp)
set_target_properties(gaitapp_python PROPERTIES OUTPUT_NAME _gaitapp
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/gaitapp)
target_link_libraries(gaitapp_python PRIVATE gaitapp_core gaitapp_builtins)
# Its studies optimize through libgaitapp_optimize.so, loaded beside libgaitapp_core.so.
add_dependencies(gaitapp_python gaitapp_optimize)
# The pure-Python part next to the extension, so build/python is importable as is.
add_custom_command(TARGET gaitapp_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/gaitapp/__init__.py
          ${PROJECT_BINARY_DIR}/python/gaitapp/__init__.py)
message(STATUS "gaitapp: Python module for ${Python3_EXECUTABLE}")

if(GAITAPP_BUILD_TESTS)
  add_test(NAME python.pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GAITAPP_EXE=$<TARGET_FILE:gaitapp>;GAITAPP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
