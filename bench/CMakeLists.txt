# Google Benchmark timings of the reference: the double value against the interval band.
add_executable(reference_bench reference_bench.cc)
shadecheck_warnings(reference_bench)
target_link_libraries(reference_bench PRIVATE shadecheck_runner benchmark::benchmark)
target_compile_definitions(reference_bench PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The binary lives at build/bench/reference_bench, as the file's comment says.
set_target_properties(reference_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                 ${PROJECT_BINARY_DIR}/bench)

# Per-pixel cost of render, reference, ideal and compare on the tradeoff scene.
add_executable(pipeline_bench pipeline_bench.cc)
shadecheck_warnings(pipeline_bench)
target_link_libraries(pipeline_bench PRIVATE shadecheck_tradeoff benchmark::benchmark)
target_compile_definitions(pipeline_bench PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(pipeline_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
