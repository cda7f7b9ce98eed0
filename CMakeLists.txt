cmake_minimum_required(VERSION 3.22)
project(clever VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# A compiler cache where Debian's ccache is installed (tools/install-deps installs it): rebuilds of an unchanged
# tree, a fresh clone's CI run included, then cost seconds instead of minutes.
find_program(CLEVER_CCACHE ccache)
if(CLEVER_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${CLEVER_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CLEVER_CCACHE})
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CLEVER_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CLEVER_BUILD_BENCH "Build the benchmarks" ON)
option(CLEVER_BUILD_E2E "Build the end-to-end tests (the clever CLI, the shipped scenarios)" ON)
option(CLEVER_WITH_RENDER "Build the OSMesa off-screen renderer" ON)
option(CLEVER_WITH_VIEW "Build the live window `clever view` (GLFW, Debian libglfw3-dev; needs the renderer)" ON)
option(CLEVER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CLEVER_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; tools/fuzz)" OFF)

include(cmake/CleverWarnings.cmake)
include(cmake/CleverInstall.cmake)

find_package(mujoco 2.2 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(nanoflann REQUIRED)
find_package(Threads REQUIRED)

# The Python bindings (python/, docs/python.md): built where pybind11 (Debian's pybind11-dev) and the
# interpreter's headers (python3-dev) are found. Debian's python3-numpy, -pandas and -pytest are
# installed for /usr/bin/python3: a python3 found first on PATH (pyenv, a venv without the system's
# packages) would not see them, so /usr/bin/python3 is the default (-DPython3_EXECUTABLE=... for
# another).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter of the bindings and tests")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_Development.Module_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
option(CLEVER_BUILD_PYTHON "Build the Python bindings (python/: needs pybind11 and the Python headers)"
       ${pybind11_FOUND})
if(CLEVER_BUILD_PYTHON AND NOT pybind11_FOUND)
  message(FATAL_ERROR "CLEVER_BUILD_PYTHON is ON but pybind11 (Debian: pybind11-dev) or the Python headers "
                      "(python3-dev) were not found; tools/install-deps installs them")
endif()

if(CLEVER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(CLEVER_BUILD_FUZZ)
  # Coverage instrumentation for libFuzzer in every library the fuzzers link.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

configure_file(cmake/build_info.h.in ${PROJECT_BINARY_DIR}/generated/clever/build_info.h @ONLY)
add_subdirectory(src)
add_subdirectory(tools)
if(CLEVER_BUILD_PYTHON)
  add_subdirectory(python)
endif()
clever_install_package()

if(CLEVER_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(CLEVER_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

if(CLEVER_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
