# Sanitizer flags for the fuzz build (-DGAITAPP_FUZZ=ON, clang only). Included by the root
# CMakeLists before any target so that core, plugins and the fuzz targets are instrumented.
# Simbody, tinyxml2 and the other Debian libraries stay uninstrumented.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GAITAPP_FUZZ needs clang (libFuzzer): configure with CXX=clang++ CC=clang")
endif()
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer -g
                    -fsanitize-ignorelist=${CMAKE_CURRENT_LIST_DIR}/ubsan_ignorelist.txt)
add_link_options(-fsanitize=address,undefined)
