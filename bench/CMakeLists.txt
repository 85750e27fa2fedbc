# The benchmark programs: Google Benchmark over the pipeline and the shading methods, and the
# minimal GL program of bench/cold_frame.sh. The scripts beside them drive the CLI (docs/benchmarks.md).
add_executable(tessera_bench bench_pipeline.cpp)
target_link_libraries(tessera_bench PRIVATE tessera benchmark::benchmark)
target_compile_definitions(tessera_bench PRIVATE TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Shading methods against triangle size (issue 5, docs/benchmarks.md).
add_executable(tessera_bench_shading bench_shading.cpp)
target_link_libraries(tessera_bench_shading PRIVATE tessera benchmark::benchmark)
target_include_directories(tessera_bench_shading PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The minimal GL program the whole `tessera render` process is held against (bench/cold_frame.sh):
# llvmpipe through OSMesa, only where OSMesa is found.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(BENCH_OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
if(BENCH_OSMESA_FOUND)
  add_executable(gl_spheres gl_spheres.cpp)
  target_compile_options(gl_spheres PRIVATE ${TESSERA_WARNINGS})
  # tessera's PNG encoder, so that both sides of the whole-process comparison encode alike.
  target_include_directories(gl_spheres PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(gl_spheres PRIVATE PkgConfig::BENCH_OSMESA PNG::PNG tessera)
endif()

# The golden model's images against the float pipeline's (docs/fixed-point.md).
add_executable(fixed_compare fixed_compare.cpp)
target_compile_options(fixed_compare PRIVATE ${TESSERA_WARNINGS})
target_link_libraries(fixed_compare PRIVATE tessera)

# tessera's PNG encoder against libpng's with the same settings (docs/benchmarks.md).
add_executable(png_encode png_encode.cpp)
target_compile_options(png_encode PRIVATE ${TESSERA_WARNINGS})
target_include_directories(png_encode PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(png_encode PRIVATE tessera PNG::PNG TBB::tbb)

# Image layers re-used across frames against the full render (docs/layers.md, bench/layer_reuse.py).
add_executable(layer_reuse layer_reuse.cpp)
target_compile_options(layer_reuse PRIVATE ${TESSERA_WARNINGS})
target_link_libraries(layer_reuse PRIVATE tessera fmt::fmt)

# A cache line's write after another core read it, plain and streamed (docs/benchmarks.md).
add_executable(page_faults page_faults.cpp)
target_compile_options(page_faults PRIVATE ${TESSERA_WARNINGS})

add_executable(shared_lines shared_lines.cpp)
target_compile_options(shared_lines PRIVATE ${TESSERA_WARNINGS})
target_include_directories(shared_lines PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shared_lines PRIVATE Threads::Threads)
