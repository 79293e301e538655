# Fuzz targets, one per reader of untrusted files (docs/cases.md#fuzzing). Each is built with the
# plain driver fuzz_main.cc; ctest replays its seed corpus (the suite's own files) and every input
# a fuzzer found (found/TARGET/) through it, so a crash once found stays a failing test until it is
# mended. bench/fuzz builds the same targets instrumented by AFL++ and fuzzes each for a set time.

# shadecheck_fuzz_target(NAME LIBRARIES... SEEDS folders-or-files... [EXTENSIONS ext...])
# EXTENSIONS: the seed files bench/fuzz starts AFL++ from (the replay takes every file given).
function(shadecheck_fuzz_target name)
  cmake_parse_arguments(PARSE_ARGV 1 fuzz "" "" "LIBRARIES;SEEDS;EXTENSIONS")
  set(target fuzz_${name})
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${name}_fuzz.cc
                           ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_main.cc)
  shadecheck_warnings(${target})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${fuzz_LIBRARIES})
  target_compile_definitions(${target} PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(shadecheck_fuzz_targets ${target})
  set(found ${CMAKE_CURRENT_SOURCE_DIR}/found/${name})
  if(EXISTS ${found})
    list(APPEND fuzz_SEEDS ${found})
  endif()
  add_test(NAME Fuzz.${name}.ReplaysItsCorpus COMMAND ${target} ${fuzz_SEEDS})
  # For bench/fuzz: the target's seeds (one a line), then its seed extensions.
  list(JOIN fuzz_SEEDS "\n" seeds)
  list(JOIN fuzz_EXTENSIONS " " extensions)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds/${name}.txt "${seeds}\nextensions ${extensions}\n")
  set_tests_properties(Fuzz.${name}.ReplaysItsCorpus PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

add_custom_target(shadecheck_fuzz_targets)
set(fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
shadecheck_fuzz_target(case_file LIBRARIES shadecheck_cases
                       SEEDS ${PROJECT_SOURCE_DIR}/cases ${PROJECT_SOURCE_DIR}/examples EXTENSIONS toml)
shadecheck_fuzz_target(binding LIBRARIES shadecheck_cases
                       SEEDS ${PROJECT_SOURCE_DIR}/shaders ${PROJECT_SOURCE_DIR}/examples
                       EXTENSIONS toml)
shadecheck_fuzz_target(rubric LIBRARIES shadecheck_grade
                       SEEDS ${PROJECT_SOURCE_DIR}/cases/rubric.toml
                             ${PROJECT_SOURCE_DIR}/examples/shading-basics/cases/rubric.toml
                       EXTENSIONS toml)
shadecheck_fuzz_target(expectations LIBRARIES shadecheck_cases
                       SEEDS ${fuzz_corpus}/expectations EXTENSIONS toml)
shadecheck_fuzz_target(report LIBRARIES shadecheck_report SEEDS ${fuzz_corpus}/report
                       EXTENSIONS json)
shadecheck_fuzz_target(journal LIBRARIES shadecheck_report SEEDS ${fuzz_corpus}/journal
                       EXTENSIONS jsonl)
shadecheck_fuzz_target(exr LIBRARIES shadecheck_golden
                       SEEDS ${PROJECT_SOURCE_DIR}/examples/golden-toon/cases EXTENSIONS exr)
shadecheck_fuzz_target(glsl LIBRARIES shadecheck_compile
                       SEEDS ${PROJECT_SOURCE_DIR}/shaders ${PROJECT_SOURCE_DIR}/tests/submissions
                       EXTENSIONS frag)
