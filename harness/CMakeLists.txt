# One library per pipeline stage; the runner sequences them, the CLI owns stdout and exit codes.
# Reading untrusted files and replacing files whole: every reader and writer of a file goes here.
shadecheck_module(shadecheck_io io)
target_link_libraries(shadecheck_io PUBLIC shadecheck_core)

# What a shadecheck process sets up about itself and where it finds its files: its memory, its
# interrupts, its executable's folder and the lecture suite it was built or installed with.
shadecheck_module(shadecheck_process process)
target_link_libraries(shadecheck_process PUBLIC shadecheck_core)
target_compile_definitions(shadecheck_process PRIVATE
                           SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SHADECHECK_BUILD_DIR="${PROJECT_BINARY_DIR}")

shadecheck_module(shadecheck_scene scene)
target_link_libraries(shadecheck_scene PUBLIC shadecheck_core)

shadecheck_module(shadecheck_cases cases)
target_link_libraries(shadecheck_cases PUBLIC shadecheck_scene shadecheck_reference
                                              tomlplusplus::tomlplusplus
                                       PRIVATE shadecheck_io)
# The lecture's binding files built in (lecture_formulas.cc): `model = "NAME"` reads their tables.
file(GLOB lecture_bindings CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${lecture_bindings})
set(lecture_bindings_inc "constexpr BuiltInBinding kLectureBindings[] = {\n")
foreach(binding IN LISTS lecture_bindings)
  get_filename_component(binding_name ${binding} NAME_WE)
  file(READ ${binding} binding_text)
  string(APPEND lecture_bindings_inc "    {\"${binding_name}\", R\"toml(${binding_text})toml\"},\n")
endforeach()
string(APPEND lecture_bindings_inc "};\n")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/harness/cases/lecture_bindings.inc
     CONTENT "${lecture_bindings_inc}" @ONLY)
target_include_directories(shadecheck_cases PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

shadecheck_module(shadecheck_compile compile)
target_link_libraries(shadecheck_compile PUBLIC shadecheck_core
                      PRIVATE shadecheck_io glslang::glslang glslang::SPIRV
                              glslang::glslang-default-resource-limits SPIRV-Tools-static)

shadecheck_module(shadecheck_render render)
target_link_libraries(shadecheck_render PUBLIC shadecheck_compile)
target_include_directories(shadecheck_render PRIVATE ${SHADECHECK_GLCOREARB_DIR})
# Headers only: both libraries are opened at run time (dlopen), each in its own symbol scope.
target_link_libraries(shadecheck_render PRIVATE ${CMAKE_DL_LIBS})
if(OSMESA_FOUND)
  target_include_directories(shadecheck_render PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_compile_definitions(shadecheck_render PRIVATE SHADECHECK_HAVE_OSMESA=1)
endif()
if(EGL_FOUND)
  target_include_directories(shadecheck_render PRIVATE ${EGL_INCLUDE_DIRS})
  target_compile_definitions(shadecheck_render PRIVATE SHADECHECK_HAVE_EGL=1)
endif()

shadecheck_module(shadecheck_compare compare)
target_link_libraries(shadecheck_compare PUBLIC shadecheck_reference)

# What a case's run produced (CaseResult) and with which parts (Environment): the runner writes
# them, the report and the grader read them.
shadecheck_module(shadecheck_results results)
target_link_libraries(shadecheck_results PUBLIC shadecheck_compare)

shadecheck_module(shadecheck_report report)
target_link_libraries(shadecheck_report PUBLIC shadecheck_results shadecheck_io
                                               nlohmann_json::nlohmann_json
                                        PRIVATE PNG::PNG)

# Golden images of shaders no formula describes: OpenEXR, float RGBA (docs/cases.md).
shadecheck_module(shadecheck_golden golden)
target_link_libraries(shadecheck_golden PUBLIC shadecheck_cases
                                        PRIVATE shadecheck_io OpenEXR::OpenEXR)

shadecheck_module(shadecheck_runner runner)
target_link_libraries(shadecheck_runner PUBLIC shadecheck_cases shadecheck_compile
                                               shadecheck_render shadecheck_results
                                        PRIVATE shadecheck_golden)

# CSV as RFC 4180 writes it: the gradebook and the tradeoff's tables.
shadecheck_module(shadecheck_csv csv)

shadecheck_module(shadecheck_mutate mutate)
target_link_libraries(shadecheck_mutate PUBLIC shadecheck_runner nlohmann_json::nlohmann_json
                                        PRIVATE shadecheck_io shadecheck_report)

# Accuracy against time (`shadecheck tradeoff`). It draws its plot with the gnuplot on PATH at
# run time and writes its tables without it, so gnuplot is optional here; the tests that draw a
# plot are skipped without it (tests/CMakeLists.txt).
shadecheck_module(shadecheck_tradeoff tradeoff)
target_link_libraries(shadecheck_tradeoff PUBLIC shadecheck_mutate PRIVATE shadecheck_csv shadecheck_io)
shadecheck_module(shadecheck_grade grade)
target_link_libraries(shadecheck_grade PUBLIC shadecheck_runner shadecheck_report shadecheck_mutate
                                        PRIVATE shadecheck_csv shadecheck_io)

# What `run`, `grade` and `merge` share around their cases: the Session (lock, plan, resume,
# journal, report files), console lines.
shadecheck_module(shadecheck_session session)
target_link_libraries(shadecheck_session PUBLIC shadecheck_runner shadecheck_report)

file(GLOB cli_sources CONFIGURE_DEPENDS cli/*.cc)
add_executable(shadecheck ${cli_sources})
shadecheck_warnings(shadecheck)
target_link_libraries(shadecheck PRIVATE shadecheck_runner CLI11::CLI11)
target_link_libraries(shadecheck PRIVATE shadecheck_mutate shadecheck_tradeoff shadecheck_grade
                                         shadecheck_session shadecheck_process)
# The binary lives at build/shadecheck, as the README's commands say.
set_target_properties(shadecheck PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(shadecheck PRIVATE SHADECHECK_VERSION="${PROJECT_VERSION}")
