cmake_minimum_required(VERSION 3.25)
project(shadecheck VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(SHADECHECK_WERROR "Treat compiler warnings as errors" ON)
option(SHADECHECK_BUILD_TESTS "Build the GoogleTest suites" ON)

include(cmake/shadecheck_warnings.cmake)

# Every dependency is a Debian 12 package; scripts/setup installs them (scripts/run and
# scripts/test source it).
find_package(PkgConfig REQUIRED)
# glslang's CMake package names Threads::Threads without finding it.
find_package(Threads REQUIRED)
find_package(SPIRV-Tools REQUIRED)
find_package(SPIRV-Tools-opt REQUIRED)
find_package(glslang REQUIRED)
find_package(glm REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)  # golden images (harness/golden)
# The GL back ends: OSMesa (Mesa before 25.1) and EGL; each is built when its package is there.
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(EGL IMPORTED_TARGET egl)
if(NOT OSMESA_FOUND AND NOT EGL_FOUND)
  message(FATAL_ERROR "shadecheck needs OSMesa or EGL: install libosmesa6-dev or libegl-dev")
endif()
# Optional: gnuplot draws `shadecheck tradeoff`'s plot, found on PATH when the command runs;
# without it the command still writes its tables, and the tests that draw a plot are skipped.
find_package(Gnuplot)
if(NOT GNUPLOT_FOUND)
  message(STATUS "gnuplot not found: `shadecheck tradeoff` writes its tables but no plot, and "
                 "the tests that draw one are skipped (apt-get install gnuplot-nox)")
endif()
find_path(SHADECHECK_GLCOREARB_DIR GL/glcorearb.h)
if(NOT SHADECHECK_GLCOREARB_DIR)
  message(FATAL_ERROR "GL/glcorearb.h not found: install libgl-dev")
endif()

add_subdirectory(core)
add_subdirectory(reference)
add_subdirectory(harness)
include(cmake/shadecheck_package.cmake)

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
