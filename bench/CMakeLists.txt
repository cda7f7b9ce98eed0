file(GLOB _benches CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc")
foreach(_b ${_benches})
  get_filename_component(_name ${_b} NAME_WE)
  add_executable(${_name} ${_b})
  target_link_libraries(${_name} PRIVATE clever::runner clever::perception benchmark::benchmark)
  if(CLEVER_WITH_RENDER)
    target_link_libraries(${_name} PRIVATE clever::render)
  endif()
  target_compile_definitions(${_name} PRIVATE CLEVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  clever_set_warnings(${_name})
endforeach()

# The LD_PRELOAD shim that times MuJoCo's step functions from outside a process (mj_step_timer.cc),
# and sim_speed_bench, which runs `clever run` under it for every scenario.
add_library(clever_mj_step_timer SHARED mj_step_timer.cc)
target_include_directories(clever_mj_step_timer
                           PRIVATE $<TARGET_PROPERTY:mujoco::mujoco,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(clever_mj_step_timer PRIVATE ${CMAKE_DL_LIBS})
clever_set_warnings(clever_mj_step_timer)
add_dependencies(sim_speed_bench clever clever_mj_step_timer)
target_compile_definitions(sim_speed_bench PRIVATE CLEVER_EXE="$<TARGET_FILE:clever>"
                                                   CLEVER_STEP_TIMER="$<TARGET_FILE:clever_mj_step_timer>")

# The coarse CI guard of issue 19: two scenarios run for 10 s each (best of 3, about 4 s in all) must
# spend at least 92 % of their stepping time inside MuJoCo's step. Measured on the loaded 2-core
# machine with the shim that leaves mj_loadXML's own step out (docs/performance.md): 0.954
# (bench_60s) and 0.983 (grasp_lift_place_release) on branch speed3, 0.935 and 0.984 on main
# 1f0e0d1. A regression the size of the old extra mj_kinematics + mj_camlight pass (about 7 % of a
# step, ../shared/MUJOCO_NOTES.md) would bring bench_60s near 0.89 (estimated, not measured) and
# fail it. A ratio of two times in one process, so a busy machine slows both alike. Labels bench and
# slow: the sanitizer stage builds no benches (CLEVER_BUILD_BENCH=OFF) and its ctest -LE "slow|..."
# would leave it out.
if(CLEVER_BUILD_TESTS)
  add_test(NAME bench.share_inside_mujoco_step
           COMMAND sim_speed_bench --repeats 3 --no-bare --min-share 0.92 --set duration_s=10
                   ${PROJECT_SOURCE_DIR}/scenarios/bench_60s.yaml
                   ${PROJECT_SOURCE_DIR}/scenarios/grasp_lift_place_release.yaml)
  set_tests_properties(bench.share_inside_mujoco_step PROPERTIES LABELS "bench;slow" TIMEOUT 120)
endif()

# Issue 17's bound: a Python control law at 4 Hz costs less than 5 % of a run's wall time. The cost of one
# call is measured where calls are many (a call every other physics tick, 2,000 calls, best of 3 runs each way)
# and scaled to 4 calls per simulated second (bench/python_callback_bench.py, docs/python.md); at 4 Hz itself
# the cost is far below the noise between identical runs. RUN_SERIAL: timings.
if(CLEVER_BUILD_TESTS AND TARGET _clever AND NOT CLEVER_SANITIZE)
  add_test(NAME bench.python_callback_4hz
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python_callback_bench.py --repeats 3
                   --scenario ${PROJECT_SOURCE_DIR}/scenarios/demo_push.yaml --set control.f_c_hz=500
                   --set duration_s=4 --check 0.05)
  set_tests_properties(bench.python_callback_4hz PROPERTIES LABELS "bench;slow;python" TIMEOUT 300 RUN_SERIAL TRUE
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()
