# tests/<module>/ mirrors the sources, its subfolders too; one GoogleTest binary per module.
include(GoogleTest)

function(shadecheck_test module)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  set(target ${module}_tests)
  add_executable(${target} ${sources})
  shadecheck_warnings(${target})
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${target} PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module})
endfunction()

shadecheck_test(core shadecheck_core)
shadecheck_test(io shadecheck_io)
shadecheck_test(process shadecheck_process)
shadecheck_test(reference shadecheck_reference shadecheck_cases)
shadecheck_test(scene shadecheck_scene)
shadecheck_test(cases shadecheck_cases)
shadecheck_test(compile shadecheck_compile)
shadecheck_test(render shadecheck_render)
shadecheck_test(compare shadecheck_compare)
shadecheck_test(results shadecheck_results)
shadecheck_test(report shadecheck_report)
shadecheck_test(runner shadecheck_runner)
shadecheck_test(e2e shadecheck_runner)
shadecheck_test(mutate shadecheck_mutate)
shadecheck_test(csv shadecheck_csv)
shadecheck_test(tradeoff shadecheck_tradeoff)
shadecheck_test(grade shadecheck_grade)
shadecheck_test(session shadecheck_session)
shadecheck_test(golden shadecheck_golden OpenEXR::OpenEXR)

# Fuzz targets, one per reader of untrusted files, replaying their corpus (tests/fuzz/).
add_subdirectory(fuzz)

# The CLI tests run the real binary.
target_compile_definitions(e2e_tests PRIVATE SHADECHECK_BINARY="$<TARGET_FILE:shadecheck>")
add_dependencies(e2e_tests shadecheck)
# The mutation check and the tradeoff run end to end too.
target_link_libraries(e2e_tests PRIVATE shadecheck_mutate shadecheck_tradeoff)
# The HTML report test writes a report of every status itself.
target_link_libraries(e2e_tests PRIVATE shadecheck_report)
# Tests that draw a plot skip themselves when CMake found no gnuplot (or none is on PATH).
if(GNUPLOT_FOUND)
  target_compile_definitions(e2e_tests PRIVATE SHADECHECK_HAVE_GNUPLOT=1)
  target_compile_definitions(tradeoff_tests PRIVATE SHADECHECK_HAVE_GNUPLOT=1)
endif()

# bench/piglit/compare.py's converter, run on one case (skipped without piglit's shader_runner).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME bench_piglit_compare
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/bench/piglit/compare_test.py
                   ${PROJECT_BINARY_DIR})
  set_tests_properties(bench_piglit_compare PROPERTIES SKIP_RETURN_CODE 77 LABELS bench)
  # Grade's feedback over the set of students' mistakes (tests/mistakes/mistakes.toml): it passes
  # when the cases catch every mistake and the feedback claims no wrong edit, and prints the
  # share the feedback names (docs/grading.md#feedback's figure, not asserted).
  add_test(NAME feedback_figure
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/bench/feedback-figure)
  set_tests_properties(feedback_figure PROPERTIES
                       ENVIRONMENT "SHADECHECK_BINARY=$<TARGET_FILE:shadecheck>"
                       LABELS bench TIMEOUT 1200)
  # The docs' links and anchors resolve, the files they name exist, the flags they give are in
  # the binary's --help and their TOML keys in the parsers' key lists (tests/docs/check_docs.py);
  # and the checker reports each kind of problem.
  add_test(NAME DocsLinksFilesAndFlags
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py
                   $<TARGET_FILE:shadecheck> --root ${PROJECT_SOURCE_DIR})
  add_test(NAME DocsCheckerCatchesBrokenLinks
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs_selftest.py)
  # The docs' shell blocks run as shown, or say why not (tests/docs/doctest.py, README.md's
  # "Shell blocks and figures in the docs"); and the doc test reports drifted output and unmarked blocks.
  add_test(NAME DocsShellBlocksRunAsShown
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/doctest.py
                   $<TARGET_FILE:shadecheck> --root ${PROJECT_SOURCE_DIR})
  add_test(NAME DocsDoctestCatchesDrift
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/doctest_selftest.py)
  # Every figure the docs mark is what its command gives now, and every committed defect image
  # is redrawn the same (scripts/docs-figures --check); and the check reports a drifted figure.
  add_test(NAME DocsFiguresMatchTheCode
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/docs-figures --check
                   --build ${CMAKE_BINARY_DIR} --root ${PROJECT_SOURCE_DIR})
  add_test(NAME DocsFiguresCatchDrift
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/docs_figures_selftest.py
                   ${CMAKE_BINARY_DIR})
  set_tests_properties(DocsLinksFilesAndFlags DocsCheckerCatchesBrokenLinks
                       DocsShellBlocksRunAsShown DocsDoctestCatchesDrift DocsFiguresMatchTheCode
                       DocsFiguresCatchDrift PROPERTIES LABELS docs)
  set_tests_properties(DocsFiguresMatchTheCode PROPERTIES TIMEOUT 300)
  # No #include points up a floor or across to a library the includer does not link
  # (tests/architecture/check_includes.py); and the checker reports each kind of such include.
  add_test(NAME IncludesKeepToTheLibrariesLinks
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_includes.py
                   --root ${PROJECT_SOURCE_DIR})
  add_test(NAME IncludeCheckerCatchesEachKind
           COMMAND Python3::Interpreter
                   ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_includes_selftest.py)
  set_tests_properties(IncludesKeepToTheLibrariesLinks IncludeCheckerCatchesEachKind
                       PROPERTIES LABELS architecture)
  # The platforms' results files against schemas written from their published rules, and the
  # ready set-ups of platforms/ run end to end under their platform's paths and limits
  # (tests/platforms/README.md); and the checker names each broken rule.
  add_test(NAME PlatformSetupsWriteValidResults
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/platforms/platform_setups_test.sh
                   $<TARGET_FILE:shadecheck>)
  add_test(NAME PlatformResultsCheckerCatchesBrokenRules
           COMMAND Python3::Interpreter
                   ${CMAKE_CURRENT_SOURCE_DIR}/platforms/check_results_selftest.py)
  set_tests_properties(PlatformSetupsWriteValidResults PlatformResultsCheckerCatchesBrokenRules
                       PROPERTIES LABELS platforms)
  set_tests_properties(PlatformSetupsWriteValidResults PROPERTIES TIMEOUT 900)
  set_tests_properties(DocsShellBlocksRunAsShown PROPERTIES TIMEOUT 300)
endif()

# The .deb: cpack -G DEB from this build folder, its Depends and files, and its binary run from an
# unpacked root (cmake/shadecheck_package.cmake); needs dpkg-deb and dpkg-shlibdeps (dpkg-dev).
find_program(SHADECHECK_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(SHADECHECK_DPKG_SHLIBDEPS)
  add_test(NAME package_deb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/deb_test.sh
                                    ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(package_deb PROPERTIES LABELS package TIMEOUT 600)
  # The .deb installed by apt in a minimal Debian 12 root (debootstrap, cached under
  # ~/.cache/shadecheck) grades under chroot, and so does platforms/gradescope's runtime bundle
  # in a root without the .deb's dependencies. Skipped without root or debootstrap; needs
  # Debian's registry. The label chroot leaves it out of `ctest -LE chroot`.
  add_test(NAME package_in_minimal_debian_root
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/debian_root_test.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(package_in_minimal_debian_root PROPERTIES LABELS "package;chroot"
                       TIMEOUT 1800 SKIP_RETURN_CODE 77)
endif()

# The CMake package (find_package(shadecheck), shadecheck_add_tests) used by a project outside the
# tree: installed into a temporary prefix, which is moved, and tests/package/consumer built and
# its ctest run against it (one test per case of the installed examples suite).
add_test(NAME package_cmake_consumer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/cmake_consumer_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(package_cmake_consumer PROPERTIES LABELS package TIMEOUT 600)

# docs/scaling.md's Slurm array job on a real one-node Slurm (munged, slurmctld, slurmd started by
# the test on private ports and folders), merged and compared with one run. Skipped where Slurm
# cannot run: not root, no slurm-wlm or munge installed, or daemons that do not start.
add_test(NAME slurm_array COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh
                                  $<TARGET_FILE:shadecheck>)
set_tests_properties(slurm_array PROPERTIES LABELS slurm TIMEOUT 600 SKIP_RETURN_CODE 77)
