add_executable(tessera_bench bench_pipeline.cpp)
target_link_libraries(tessera_bench PRIVATE tessera benchmark::benchmark)
target_compile_definitions(tessera_bench PRIVATE TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Shading methods against triangle size (issue 5, docs/benchmarks.md).
add_executable(tessera_bench_shading bench_shading.cpp)
target_link_libraries(tessera_bench_shading PRIVATE tessera benchmark::benchmark)
target_include_directories(tessera_bench_shading PRIVATE ${PROJECT_SOURCE_DIR}/tests)
