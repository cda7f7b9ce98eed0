# A project outside clever that uses the installed package: tests/install/install_test.sh configures it with
# CMAKE_PREFIX_PATH=PREFIX, builds and runs it.
cmake_minimum_required(VERSION 3.22)
project(clever_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(clever 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE clever::control)
