# `cmake --install build --prefix P` and `cpack -G DEB` (docs/install in README.md).
# The binary looks for its data in ../share/shadecheck beside itself (harness/cli/cli_common.h,
# kInstalledDataDir), so the destinations are fixed rather than taken from GNUInstallDirs.
install(TARGETS shadecheck RUNTIME DESTINATION bin)
# The lecture suite, and everything the commands read at run time: binding files and the
# corrected variants (shaders/fixed/, read by tradeoff), cases with expectations and rubric.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders ${PROJECT_SOURCE_DIR}/cases
        DESTINATION share/shadecheck)
# Example suites of one's own (examples/*/, docs/using.md), for --suite and shadecheck_add_tests.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples DESTINATION share/shadecheck)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION share/doc/shadecheck)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION share/doc/shadecheck)

# The CMake package: find_package(shadecheck CONFIG) gives shadecheck::shadecheck and
# shadecheck_add_tests() (cmake/shadecheckConfig.cmake.in, docs/using.md). PREFIX/lib/cmake/NAME
# is one of the places find_package searches under each prefix; the config finds the binary and
# the data relative to itself, so a moved prefix works too.
include(CMakePackageConfigHelpers)
set(SHADECHECK_INSTALL_BINDIR bin)
set(SHADECHECK_INSTALL_DATADIR share/shadecheck)
set(SHADECHECK_INSTALL_CMAKEDIR lib/cmake/shadecheck)
configure_package_config_file(
  ${PROJECT_SOURCE_DIR}/cmake/shadecheckConfig.cmake.in
  ${PROJECT_BINARY_DIR}/shadecheckConfig.cmake
  INSTALL_DESTINATION ${SHADECHECK_INSTALL_CMAKEDIR}
  PATH_VARS SHADECHECK_INSTALL_BINDIR SHADECHECK_INSTALL_DATADIR)
# Only an executable: any architecture's project may use it (no CMAKE_SIZEOF_VOID_P check).
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/shadecheckConfigVersion.cmake COMPATIBILITY SameMinorVersion
  ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/shadecheckConfig.cmake
              ${PROJECT_BINARY_DIR}/shadecheckConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/shadecheckAddTests.cmake
              ${PROJECT_SOURCE_DIR}/cmake/shadecheckDiscoverTests.cmake
        DESTINATION ${SHADECHECK_INSTALL_CMAKEDIR})

# Installing needs only the shadecheck binary: cpack (and `make install`) then package what is
# built instead of building every test and benchmark first (the package test runs from ctest).
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

set(CPACK_PACKAGE_NAME shadecheck)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Checks GLSL lighting shaders pixel by pixel against a reference inside GLSL's precision bands")
set(CPACK_PACKAGE_CONTACT "shadecheck maintainers")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # shadecheck_VERSION_ARCH.deb
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
# What the binary links, found by dpkg-shlibdeps: toml++, libpng, OpenEXR, zlib, libstdc++, glibc
# (glslang and SPIRV-Tools are static libraries in Debian 12). OSMesa is opened at run time (dlopen), so
# dpkg-shlibdeps cannot see it: it is named here.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6")
# --renderer egl (Mesa's llvmpipe through EGL, also opened at run time) and tradeoff's plot.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libegl1, libegl-mesa0, libgl1-mesa-dri, gnuplot-nox | gnuplot")
include(CPack)
