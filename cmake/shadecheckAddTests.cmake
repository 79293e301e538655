# shadecheck_add_tests(): one CTest test per case of a suite (docs/using.md, "CMake and CTest").
#
#   shadecheck_add_tests(SUITE dir
#                        [FILTER glob...] [EXCLUDE glob...]
#                        [SHADERS dir...]
#                        [RENDERER name]
#                        [TEST_PREFIX prefix]
#                        [REPORT_DIR dir]
#                        [DISCOVERY_TIMEOUT seconds])
#
# The cases are found when the project is built, not when it is configured (as
# gtest_discover_tests finds a test binary's tests): a target of the `all` build runs
# `shadecheck list --json --suite dir` and writes a CTest script of one add_test per case, which
# the directory's TEST_INCLUDE_FILES hands to ctest. Adding or removing a case file re-runs that
# (the suite's files are globbed with CONFIGURE_DEPENDS). Each test is named PREFIX + its case id,
# labelled with its shader (ctest -L glossy), and runs
#
#   shadecheck run --suite dir [--shaders d]... [--renderer r] --filter <id, glob-escaped>
#                  --report-dir REPORT_DIR/<test name>
#
# SHADERS folders are passed as --shaders in order (the first, falling back to the next): a
# project's own .vert/.frag files checked against the suite's cases. Cases the suite's
# expectations file skips are registered DISABLED.
#
# This file is part of the installed package (shadecheckConfig.cmake includes it) and also the
# library of shadecheckDiscoverTests.cmake, the script the build runs.

if(CMAKE_VERSION VERSION_LESS 3.19)
  message(FATAL_ERROR "shadecheck_add_tests needs CMake 3.19 or later (for string(JSON)); "
                      "this is CMake ${CMAKE_VERSION}")
endif()

# `value` as one bracket argument, [=[value]=], with enough '=' that nothing in value closes it.
function(_shadecheck_bracket out value)
  set(eq "=")
  string(FIND "${value}]" "]${eq}]" at)
  while(NOT at EQUAL -1)
    string(APPEND eq "=")
    string(FIND "${value}]" "]${eq}]" at)
  endwhile()
  set(${out} "[${eq}[${value}]${eq}]" PARENT_SCOPE)
endfunction()

function(_shadecheck_fail)
  string(JOIN "" text ${ARGV})
  message(FATAL_ERROR "shadecheck_add_tests: ${text}")
endfunction()

function(shadecheck_add_tests)
  if(NOT TARGET shadecheck::shadecheck)
    _shadecheck_fail("no target shadecheck::shadecheck: call find_package(shadecheck) first")
  endif()

  # The arguments are read one by one from ARGV<i> rather than through cmake_parse_arguments:
  # a glob such as 'dir/case\[x*' holds an unbalanced '[', and a CMake list does not split at a
  # ';' inside brackets, so two such globs would run together in a list. Every value goes
  # straight into generated CMake code as a bracket argument instead.
  set(single SUITE RENDERER TEST_PREFIX REPORT_DIR DISCOVERY_TIMEOUT)
  set(multi FILTER EXCLUDE SHADERS)
  set(keyword "")
  set(selection_code "")  # --filter/--exclude arguments, as CMake code
  set(shaders_code "")    # --shaders arguments, as CMake code
  set(values 0)
  if(ARGC GREATER 0)
    math(EXPR last "${ARGC} - 1")
    foreach(i RANGE 0 ${last})
      set(value "${ARGV${i}}")
      if(value IN_LIST single OR value IN_LIST multi)
        if(NOT keyword STREQUAL "" AND values EQUAL 0)
          _shadecheck_fail("${keyword} needs a value")
        endif()
        if(value IN_LIST single AND DEFINED arg_${value})
          _shadecheck_fail("${value} is given twice")
        endif()
        set(keyword "${value}")
        set(values 0)
        continue()
      endif()
      if(keyword STREQUAL "")
        _shadecheck_fail("unexpected argument '${value}' (the keywords are SUITE, FILTER, EXCLUDE, "
                         "SHADERS, RENDERER, TEST_PREFIX, REPORT_DIR, DISCOVERY_TIMEOUT)")
      endif()
      math(EXPR values "${values} + 1")
      if(keyword IN_LIST single)
        set(arg_${keyword} "${value}")
        set(keyword "")  # one value only: the next argument must be a keyword
      elseif(keyword STREQUAL "SHADERS")
        get_filename_component(folder "${value}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
        if(NOT IS_DIRECTORY "${folder}")
          _shadecheck_fail("SHADERS folder ${folder} does not exist")
        endif()
        _shadecheck_bracket(quoted "${folder}")
        string(APPEND shaders_code " --shaders ${quoted}")
      else()
        string(TOLOWER "--${keyword}" option)
        _shadecheck_bracket(quoted "${value}")
        string(APPEND selection_code " ${option} ${quoted}")
      endif()
    endforeach()
  endif()
  if(NOT keyword STREQUAL "" AND values EQUAL 0)
    _shadecheck_fail("${keyword} needs a value")
  endif()

  if(NOT DEFINED arg_SUITE OR arg_SUITE STREQUAL "")
    _shadecheck_fail("SUITE is required: the folder holding the suite's shaders/ and cases/")
  endif()
  get_filename_component(suite "${arg_SUITE}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT IS_DIRECTORY "${suite}")
    _shadecheck_fail("SUITE folder ${suite} does not exist")
  endif()
  foreach(sub shaders cases)
    if(NOT IS_DIRECTORY "${suite}/${sub}")
      _shadecheck_fail("SUITE folder ${suite} has no ${sub}/ folder (a suite holds its binding "
                       "files and shaders in shaders/ and its case files in cases/)")
    endif()
  endforeach()

  set(prefix "")
  if(DEFINED arg_TEST_PREFIX)
    set(prefix "${arg_TEST_PREFIX}")
  endif()
  if(DEFINED arg_REPORT_DIR)
    get_filename_component(report_dir "${arg_REPORT_DIR}" ABSOLUTE
                           BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  else()
    set(report_dir "${CMAKE_CURRENT_BINARY_DIR}/shadecheck-report")
  endif()
  set(timeout 60)
  if(DEFINED arg_DISCOVERY_TIMEOUT)
    if(NOT arg_DISCOVERY_TIMEOUT MATCHES "^[1-9][0-9]*$")
      _shadecheck_fail("DISCOVERY_TIMEOUT '${arg_DISCOVERY_TIMEOUT}' is not a number of seconds")
    endif()
    set(timeout "${arg_DISCOVERY_TIMEOUT}")
  endif()
  set(renderer_code "")
  if(DEFINED arg_RENDERER)
    _shadecheck_bracket(quoted "${arg_RENDERER}")
    set(renderer_code " --renderer ${quoted}")
  endif()

  # One set of files per call, numbered in the order of the calls in this directory.
  get_property(calls DIRECTORY PROPERTY SHADECHECK_ADD_TESTS_CALLS)
  if(NOT calls)
    set(calls 0)
  endif()
  math(EXPR calls "${calls} + 1")
  set_property(DIRECTORY PROPERTY SHADECHECK_ADD_TESTS_CALLS ${calls})
  set(base "${CMAKE_CURRENT_BINARY_DIR}/shadecheck_tests_${calls}")
  set(args_file "${base}_args.cmake")
  set(tests_file "${base}_tests.cmake")
  set(include_file "${base}_include.cmake")

  # What the discovery script needs, as CMake code it includes: `shadecheck list`'s arguments
  # inside an execute_process call (so no value passes through a list), and the fixed part of
  # every test's command line.
  _shadecheck_bracket(q_suite "${suite}")
  _shadecheck_bracket(q_prefix "${prefix}")
  _shadecheck_bracket(q_report "${report_dir}")
  _shadecheck_bracket(q_workdir "${CMAKE_CURRENT_BINARY_DIR}")
  _shadecheck_bracket(q_run "run --suite ${q_suite}${shaders_code}${renderer_code}")
  string(CONCAT args
         "# Written by shadecheck_add_tests() in ${CMAKE_CURRENT_LIST_FILE}; read by "
         "shadecheckDiscoverTests.cmake.\n"
         "set(_shadecheck_suite ${q_suite})\n"
         "set(_shadecheck_prefix ${q_prefix})\n"
         "set(_shadecheck_report_dir ${q_report})\n"
         "set(_shadecheck_working_dir ${q_workdir})\n"
         "set(_shadecheck_run_code ${q_run})\n"
         "macro(_shadecheck_list_cases)\n"
         "  execute_process(COMMAND \"\${SHADECHECK_EXECUTABLE}\" list --json --suite ${q_suite}"
         "${selection_code}\n"
         "                  RESULT_VARIABLE _shadecheck_result OUTPUT_VARIABLE _shadecheck_json\n"
         "                  ERROR_VARIABLE _shadecheck_error TIMEOUT ${timeout})\n"
         "endmacro()\n")
  # Rewritten only when it changes, so that configuring again does not find the cases again.
  set(old "")
  if(EXISTS "${args_file}")
    file(READ "${args_file}" old)
  endif()
  if(NOT old STREQUAL args)
    file(WRITE "${args_file}" "${args}")
  endif()

  file(GLOB_RECURSE suite_files CONFIGURE_DEPENDS "${suite}/cases/*" "${suite}/shaders/*")
  set(script "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/shadecheckDiscoverTests.cmake")
  add_custom_command(
    OUTPUT "${tests_file}"
    COMMAND "${CMAKE_COMMAND}" -D "SHADECHECK_EXECUTABLE=$<TARGET_FILE:shadecheck::shadecheck>"
            -D "SHADECHECK_ARGS_FILE=${args_file}" -D "SHADECHECK_TESTS_FILE=${tests_file}"
            -P "${script}"
    DEPENDS "${args_file}" "${script}" "${CMAKE_CURRENT_FUNCTION_LIST_FILE}"
            "$<TARGET_FILE:shadecheck::shadecheck>" ${suite_files}
    COMMENT "shadecheck: finding the cases of ${suite}"
    VERBATIM)
  add_custom_target(shadecheck_tests_${calls} ALL DEPENDS "${tests_file}")

  # Until the project is built there are no cases to run: one test that fails and says so.
  _shadecheck_bracket(q_tests "${tests_file}")
  _shadecheck_bracket(q_not_built "${prefix}shadecheck_tests_${calls}_NOT_BUILT")
  file(WRITE "${include_file}"
       "if(EXISTS ${q_tests})\n"
       "  include(${q_tests})\n"
       "else()\n"
       "  add_test(${q_not_built} ${q_not_built})\n"
       "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${include_file}")
endfunction()
