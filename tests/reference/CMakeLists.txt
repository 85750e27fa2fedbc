# The reference renderer (Mesa's llvmpipe through OSMesa) and the differential tests against it
# (docs/testing.md). Built only where OSMesa is found.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
if(NOT OSMESA_FOUND)
  if(TESSERA_REQUIRE_REFERENCE)
    message(FATAL_ERROR "OSMesa not found (pkg-config osmesa): the differential tests cannot be "
      "built, and TESSERA_REQUIRE_REFERENCE is on; install libosmesa6-dev (scripts/setup-debian.sh)")
  endif()
  message(STATUS "OSMesa not found: the reference renderer and its tests are not built")
  return()
endif()

add_library(tessera_reference_lib STATIC reference.cpp reference_blend.cpp reference_camera.cpp
  reference_fog.cpp reference_environment.cpp
  reference_image.cpp
  reference_lines.cpp reference_stencil.cpp
  reference_vertices.cpp resolve.cpp)
target_include_directories(tessera_reference_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(tessera_reference_lib PRIVATE ${TESSERA_WARNINGS} ${TESSERA_TEST_OPTIMIZE})
target_link_libraries(tessera_reference_lib PUBLIC tessera PkgConfig::OSMESA PRIVATE fmt::fmt)

# The program is the benchmarks' peer and a user's tool; no test runs it, so the sanitizer build
# (which builds no benchmarks) leaves it out.
if(NOT TESSERA_SANITIZE)
  add_executable(tessera_reference main.cpp)
  target_compile_options(tessera_reference PRIVATE ${TESSERA_WARNINGS})
  target_link_libraries(tessera_reference PRIVATE tessera_reference_lib CLI11::CLI11 fmt::fmt)
endif()

add_executable(tessera_reference_tests reference_test.cpp texture_reference_test.cpp
  line_reference_test.cpp fog_reference_test.cpp stencil_reference_test.cpp
  rect_reference_test.cpp shadow_reference_test.cpp environment_reference_test.cpp
  blend_reference_test.cpp vertex_source_test.cpp differential.cpp)
target_include_directories(tessera_reference_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(tessera_reference_tests PRIVATE ${TESSERA_WARNINGS} ${TESSERA_TEST_OPTIMIZE})
target_link_libraries(tessera_reference_tests PRIVATE tessera_reference_lib GTest::gtest fmt::fmt)
target_compile_definitions(tessera_reference_tests PRIVATE
  TESSERA_REFERENCE_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes"
  TESSERA_BENCH_SCENES="${PROJECT_SOURCE_DIR}/bench")
# Under the sanitizers llvmpipe's JIT runs fine; OSMesa's own process-lifetime allocations are
# kept out of LeakSanitizer's report (lsan.supp, docs/testing.md).
gtest_discover_tests(tessera_reference_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 300 ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
