include(GoogleTest)
# One test binary per layer: every tests/<layer>/*_test.cc goes into <layer>_tests.
function(clever_add_layer_tests layer)
  file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cc")
  if(NOT _tests)
    return()
  endif()
  add_executable(${layer}_tests ${_tests})
  target_link_libraries(${layer}_tests PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${layer}_tests PRIVATE CLEVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    CLEVER_BINARY_DIR="${PROJECT_BINARY_DIR}")
  clever_set_warnings(${layer}_tests)
  gtest_discover_tests(${layer}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${layer})
endfunction()

clever_add_layer_tests(core        clever::core)
clever_add_layer_tests(control     clever::control)
clever_add_layer_tests(calibration clever::calibration)
clever_add_layer_tests(sensors     clever::sensors)
clever_add_layer_tests(operator    clever::operator)
clever_add_layer_tests(safety      clever::safety)
clever_add_layer_tests(skills      clever::skills)
clever_add_layer_tests(perception  clever::perception)
clever_add_layer_tests(audio       clever::audio)
clever_add_layer_tests(sim         clever::sim clever::skills clever::control)
clever_add_layer_tests(scenario    clever::scenario)
clever_add_layer_tests(runner      clever::runner)
clever_add_layer_tests(sweep       clever::sweep)
if(CLEVER_WITH_RENDER)
  clever_add_layer_tests(render    clever::render clever::runner)
endif()
if(TARGET clever_view)
  clever_add_layer_tests(view      clever::view)
endif()
# End-to-end tests drive the `clever` executable.
if(CLEVER_BUILD_E2E)
  clever_add_layer_tests(e2e         clever::runner)
endif()
if(TARGET e2e_tests)
  add_dependencies(e2e_tests clever)
  target_compile_definitions(e2e_tests PRIVATE CLEVER_EXE="$<TARGET_FILE:clever>")
  target_link_libraries(e2e_tests PRIVATE nlohmann_json::nlohmann_json)
endif()
# `clever view` under Xvfb with xdotool (label xvfb; each test skips with its reason when xvfb-run or
# xdotool is missing).
if(TARGET clever_view AND TARGET clever AND CLEVER_BUILD_E2E)
  add_executable(view_e2e_tests ${CMAKE_CURRENT_SOURCE_DIR}/view_e2e/view_xvfb_test.cc)
  target_link_libraries(view_e2e_tests PRIVATE clever::operator nlohmann_json::nlohmann_json GTest::gtest
                                               GTest::gtest_main)
  target_compile_definitions(view_e2e_tests PRIVATE CLEVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    CLEVER_EXE="$<TARGET_FILE:clever>")
  add_dependencies(view_e2e_tests clever)
  clever_set_warnings(view_e2e_tests)
  gtest_discover_tests(view_e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS xvfb TIMEOUT 300)
endif()
# Every shipped scenario with an `expect:` section runs as its own test and passes when `clever run`
# exits 0 (every expectation held). The zigzag scenarios run in e2e/zigzag_test.cc, bench_60s.yaml
# is a benchmark. Editing a scenario reconfigures, so a new `expect:` is picked up.
if(TARGET clever AND CLEVER_BUILD_E2E)
  set(_covered_elsewhere zigzag_classic zigzag_shunting bench_60s)
  # scenarios/faults/: one scenario per injected fault (docs/robustness.md), as scenario.faults.NAME.
  file(GLOB _scenarios CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scenarios/*.yaml"
       "${PROJECT_SOURCE_DIR}/scenarios/faults/*.yaml")
  foreach(_scenario IN LISTS _scenarios)
    get_filename_component(_name "${_scenario}" NAME_WLE)
    get_filename_component(_dir "${_scenario}" DIRECTORY)
    if(_dir MATCHES "/faults$")
      set(_name "faults.${_name}")
    endif()
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_scenario}")
    file(READ "${_scenario}" _content)
    if(_name IN_LIST _covered_elsewhere OR NOT _content MATCHES "(^|\n)expect:")
      continue()
    endif()
    add_test(NAME scenario.${_name}
             COMMAND $<TARGET_FILE:clever> run ${_scenario} --quiet --no-video --no-plot --out
                     ${PROJECT_BINARY_DIR}/scenario_runs/${_name})
    set_tests_properties(scenario.${_name} PROPERTIES LABELS "e2e;scenario_run" TIMEOUT 600)
  endforeach()
endif()
# tools/plot-localisation on the replay_cup run of the scenario test above (its outputs), and its refusal of
# a directory that is no replay run.
if(TARGET clever AND CLEVER_BUILD_E2E)
  set_tests_properties(scenario.replay_cup PROPERTIES FIXTURES_SETUP replay_cup_run)
  add_test(NAME tools.plot_localisation
           COMMAND ${PROJECT_SOURCE_DIR}/tools/plot-localisation ${PROJECT_BINARY_DIR}/scenario_runs/replay_cup
                   --out ${PROJECT_BINARY_DIR}/plot_localisation_test/plot.png)
  add_test(NAME tools.plot_localisation_refuses_a_run_without_a_scan
           COMMAND ${PROJECT_SOURCE_DIR}/tools/plot-localisation ${PROJECT_SOURCE_DIR}/scenarios)
  set_tests_properties(tools.plot_localisation PROPERTIES FIXTURES_REQUIRED replay_cup_run LABELS e2e TIMEOUT 120)
  set_tests_properties(tools.plot_localisation_refuses_a_run_without_a_scan PROPERTIES WILL_FAIL FALSE
                       PASS_REGULAR_EXPRESSION "no scan.ply" LABELS e2e TIMEOUT 60)
endif()
# A sweep end to end through a one-node Slurm and GNU parallel; skips (77) when not root or when
# Slurm cannot start.
if(TARGET clever)
  add_test(NAME slurm_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/run_sweep_on_slurm.sh
                                    $<TARGET_FILE:clever>)
  set_tests_properties(slurm_sweep PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
# `cmake --install` into a temporary prefix, then the installed `clever` and a find_package(clever) consumer
# with the source tree out of reach (tests/install/install_test.sh). Not in the sanitizer tree: its libraries
# need -fsanitize in the consumer too.
if(TARGET clever AND NOT CLEVER_SANITIZE)
  add_test(NAME install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_SOURCE_DIR}
                                     ${PROJECT_BINARY_DIR} ${CMAKE_COMMAND})
  set_tests_properties(install PROPERTIES LABELS install TIMEOUT 300)
endif()
# Every layer's #include lines against README.md's "What is where" table, and the checker's own self-test.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layers.includes COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_includes.py
                                      ${PROJECT_SOURCE_DIR})
add_test(NAME layers.check_includes_selftest
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_includes_test.py)
set_tests_properties(layers.includes layers.check_includes_selftest PROPERTIES LABELS layers TIMEOUT 60)
# The documentation's runnable commands (README.md, scenarios/README.md, docs/*.md), in the order
# written, from a fresh work directory; fails on a failing command, a missing output the docs name
# or an unmarked shell block (tools/check-docs). Release tree only, with the end-to-end tests.
if(TARGET clever AND CLEVER_BUILD_E2E AND CLEVER_WITH_RENDER)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME docs COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check-docs
                               --source ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR})
    set_tests_properties(docs PROPERTIES LABELS docs TIMEOUT 600 RUN_SERIAL TRUE)
    add_test(NAME docs.checker_fails_bad_docs_and_passes_good_ones
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs_test.sh ${PROJECT_SOURCE_DIR}
                     ${PROJECT_BINARY_DIR})
    set_tests_properties(docs.checker_fails_bad_docs_and_passes_good_ones PROPERTIES LABELS docs)
  endif()
endif()
# The Python API (tests/python/*.py, pytest) against the module built into BUILD/python, one ctest per
# file (label python). Not in the sanitizer tree: a Python interpreter cannot load an ASan-built
# module without preloading the runtime (.ci/run leaves the label out there).
if(TARGET _clever AND NOT CLEVER_SANITIZE)
  file(GLOB _py_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py")
  foreach(_py_test IN LISTS _py_tests)
    get_filename_component(_name "${_py_test}" NAME_WE)
    add_test(NAME python.${_name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_py_test})
    set_tests_properties(python.${_name} PROPERTIES LABELS python TIMEOUT 600
                         ENVIRONMENT "CLEVER_PYTHON_DIR=${PROJECT_BINARY_DIR}/python")
  endforeach()
  # `pip install .` offline into a fresh venv (tests/python/pip_install_test.sh); RUN_SERIAL: pip builds the
  # module in this build tree.
  add_test(NAME python.pip_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/pip_install_test.sh
                                           ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${Python3_EXECUTABLE})
  set_tests_properties(python.pip_install PROPERTIES LABELS "python;install" TIMEOUT 600 RUN_SERIAL TRUE)
endif()
