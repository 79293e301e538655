# A project outside shadecheck's tree that tests shaders with it (tests/package/cmake_consumer_test.sh):
# find_package(shadecheck) from an installed prefix, and one CTest test per case of a suite.
cmake_minimum_required(VERSION 3.19)
project(shadecheck_consumer NONE)  # no compiler: shadecheck is only run
enable_testing()

find_package(shadecheck 0.1 CONFIG REQUIRED)

# The installed example suite unless told otherwise.
set(CONSUMER_SUITE "${shadecheck_EXAMPLES_DIR}/shading-basics" CACHE PATH "the suite tested")
# Folders of .vert/.frag files to check against the suite's cases as well (tests prefixed
# "mine:"), falling back to the suite's own shaders for what they lack.
set(CONSUMER_SHADERS "" CACHE STRING "shader folders tested against the suite, ';'-separated")

shadecheck_add_tests(SUITE "${CONSUMER_SUITE}" TEST_PREFIX "suite:")
if(CONSUMER_SHADERS)
  shadecheck_add_tests(SUITE "${CONSUMER_SUITE}" SHADERS ${CONSUMER_SHADERS}
                       "${CONSUMER_SUITE}/shaders" TEST_PREFIX "mine:")
endif()
