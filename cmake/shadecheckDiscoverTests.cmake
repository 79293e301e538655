# Run by the build for each shadecheck_add_tests() call (shadecheckAddTests.cmake):
#
#   cmake -D SHADECHECK_EXECUTABLE=... -D SHADECHECK_ARGS_FILE=... -D SHADECHECK_TESTS_FILE=...
#         -P shadecheckDiscoverTests.cmake
#
# asks `shadecheck list --json` for the suite's cases and writes SHADECHECK_TESTS_FILE, a CTest
# script with one add_test per case.

foreach(var SHADECHECK_EXECUTABLE SHADECHECK_ARGS_FILE SHADECHECK_TESTS_FILE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "shadecheckDiscoverTests.cmake needs -D ${var}=...")
  endif()
endforeach()

include("${CMAKE_CURRENT_LIST_DIR}/shadecheckAddTests.cmake")
include("${SHADECHECK_ARGS_FILE}")

_shadecheck_list_cases()
if(NOT _shadecheck_result STREQUAL "0")
  message(FATAL_ERROR "`shadecheck list` of the suite ${_shadecheck_suite} failed "
                      "(exit ${_shadecheck_result}):\n${_shadecheck_error}")
endif()
string(JSON count ERROR_VARIABLE json_error LENGTH "${_shadecheck_json}")
if(json_error)
  message(FATAL_ERROR "shadecheck list --json printed no JSON array for ${_shadecheck_suite}: "
                      "${json_error}")
endif()

_shadecheck_bracket(q_exe "${SHADECHECK_EXECUTABLE}")
_shadecheck_bracket(q_workdir "${_shadecheck_working_dir}")
set(script "# The cases of ${_shadecheck_suite}, from `shadecheck list --json`.\n")
set(disabled 0)
if(count GREATER 0)
  math(EXPR last "${count} - 1")
  foreach(i RANGE 0 ${last})
    string(JSON id GET "${_shadecheck_json}" ${i} id)
    string(JSON shader GET "${_shadecheck_json}" ${i} shader)
    string(JSON expect GET "${_shadecheck_json}" ${i} expect)
    # --filter takes an fnmatch(3) glob: the id with its special characters escaped selects
    # exactly this case (sweep ids hold brackets: dir/case[material.shininess=8]).
    string(REPLACE "\\" "\\\\" glob "${id}")
    foreach(special "*" "?" "[" "]")
      string(REPLACE "${special}" "\\${special}" glob "${glob}")
    endforeach()
    set(name "${_shadecheck_prefix}${id}")
    _shadecheck_bracket(q_name "${name}")
    _shadecheck_bracket(q_glob "${glob}")
    _shadecheck_bracket(q_report "${_shadecheck_report_dir}/${name}")
    _shadecheck_bracket(q_shader "${shader}")
    string(APPEND script
           "add_test(${q_name} ${q_exe} ${_shadecheck_run_code} --filter ${q_glob} "
           "--report-dir ${q_report})\n"
           "set_tests_properties(${q_name} PROPERTIES LABELS ${q_shader} "
           "WORKING_DIRECTORY ${q_workdir})\n")
    if(expect STREQUAL "skip")  # the suite's expectations file skips it: ctest does not run it
      string(APPEND script "set_tests_properties(${q_name} PROPERTIES DISABLED TRUE)\n")
      math(EXPR disabled "${disabled} + 1")
    endif()
  endforeach()
endif()
file(WRITE "${SHADECHECK_TESTS_FILE}" "${script}")
message(STATUS "shadecheck: ${count} cases of ${_shadecheck_suite} (${disabled} skipped)")
