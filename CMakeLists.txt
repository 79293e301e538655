cmake_minimum_required(VERSION 3.25)
project(shadecheck LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(SHADECHECK_WERROR "Treat compiler warnings as errors" ON)
option(SHADECHECK_BUILD_TESTS "Build the GoogleTest suites" ON)

include(cmake/shadecheck_warnings.cmake)

# Every dependency is a Debian 12 package; scripts/deps installs them.
find_package(PkgConfig REQUIRED)
find_package(SPIRV-Tools REQUIRED)
find_package(SPIRV-Tools-opt REQUIRED)
find_package(glslang REQUIRED)
find_package(glm REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_subdirectory(reference)
add_subdirectory(harness)

option(SHADECHECK_BUILD_BENCH "Build the benchmarks" ON)
if(SHADECHECK_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(SHADECHECK_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
