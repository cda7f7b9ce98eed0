# libFuzzer targets for the readers of hostile input (issue 18). Configured only with
# -DCLEVER_BUILD_FUZZ=ON and clang (Debian clang-14 and libclang-rt-14-dev); tools/fuzz builds and runs
# them: CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DCLEVER_BUILD_FUZZ=ON ...
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CLEVER_BUILD_FUZZ needs clang for libFuzzer: configure with CC=clang-14 CXX=clang++-14")
endif()

function(clever_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${name}.cc ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_compile_definitions(${name} PRIVATE CLEVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

clever_add_fuzzer(fuzz_scenario DEPS clever::scenario)
clever_add_fuzzer(fuzz_set DEPS clever::scenario)
clever_add_fuzzer(fuzz_sweep DEPS clever::sweep)
# The golden reader alone (runner/golden.cc needs only core): the rest of the runner layer is not built.
clever_add_fuzzer(fuzz_golden SOURCES ${PROJECT_SOURCE_DIR}/src/runner/golden.cc DEPS clever::core)
# The state file reader (MuJoCo, for the model the recording must match), the taught motion file
# (runner/taught_motion_file.cc and the number formatting of trajectory_log.cc) and the clouds.
clever_add_fuzzer(fuzz_state DEPS clever::sim)
clever_add_fuzzer(fuzz_taught SOURCES ${PROJECT_SOURCE_DIR}/src/runner/taught_motion_file.cc
                  ${PROJECT_SOURCE_DIR}/src/runner/trajectory_log.cc DEPS clever::scenario clever::skills)
clever_add_fuzzer(fuzz_cloud DEPS clever::perception)
# The recorded operator timeline (operator: core only), the scan sidecar (perception) and the
# localisation file (runner/localisation_file.cc alone: yaml-cpp through the scenario layer).
clever_add_fuzzer(fuzz_timeline DEPS clever::operator)
clever_add_fuzzer(fuzz_scan_info DEPS clever::perception)
clever_add_fuzzer(fuzz_localisation SOURCES ${PROJECT_SOURCE_DIR}/src/runner/localisation_file.cc
                  DEPS clever::scenario)
