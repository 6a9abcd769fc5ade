# libFuzzer targets for the input readers (docs/errors.md). Built only with -DGAITAPP_FUZZ=ON;
# scripts/fuzz.sh configures, builds and runs them.
foreach(target fuzz_osim fuzz_storage fuzz_external_loads fuzz_actuator_set fuzz_study fuzz_sweep)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE gaitapp_builtins gaitapp_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The study target checks studies against the pendulum fixture (tests/data/fixtures).
foreach(target fuzz_study fuzz_sweep)
  target_compile_definitions(${target} PRIVATE
    GAITAPP_FUZZ_PENDULUM="${PROJECT_SOURCE_DIR}/tests/data/fixtures/pendulum.osim")
endforeach()
# The sweep target's base study: a study seed that passes every check.
target_compile_definitions(fuzz_sweep PRIVATE
  GAITAPP_FUZZ_SWEEP_BASE="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/fuzz_study/pendulum_weaken.xml")
