# Layers, lowest first. Only `sim` and `render` may include MuJoCo.
clever_add_layer(core        DEPS Eigen3::Eigen)
target_include_directories(clever_core PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
clever_add_layer(control     DEPS clever::core)
clever_add_layer(calibration DEPS clever::core)
clever_add_layer(sensors     DEPS clever::core)
clever_add_layer(operator    DEPS clever::core)
clever_add_layer(safety      DEPS clever::core)
clever_add_layer(perception  DEPS clever::core nanoflann::nanoflann nlohmann_json::nlohmann_json)
clever_add_layer(skills      DEPS clever::core clever::control clever::calibration clever::perception)
# Debian's libsndfile1-dev ships a pkg-config file only (no CMake config).
clever_find_pkg(SNDFILE sndfile)
clever_add_layer(audio       DEPS clever::core PkgConfig::SNDFILE)
clever_add_layer(sim         DEPS clever::core clever::sensors clever::control mujoco::mujoco)
clever_add_layer(scenario    DEPS clever::core clever::control clever::sensors clever::operator clever::safety yaml-cpp)
clever_add_layer(runner      DEPS clever::sim clever::control clever::calibration clever::skills clever::perception clever::audio clever::operator clever::safety
                                  clever::scenario nlohmann_json::nlohmann_json)
clever_add_layer(sweep       DEPS clever::scenario nlohmann_json::nlohmann_json)
if(CLEVER_WITH_RENDER)
  clever_find_pkg(OSMESA osmesa)  # cmake/CleverInstall.cmake: found again by cleverConfig.cmake
  clever_add_layer(render    DEPS clever::core clever::runner mujoco::mujoco PkgConfig::OSMESA)
endif()
