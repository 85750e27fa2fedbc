find_package(GTest REQUIRED)
include(GoogleTest)
# Tests sit in one binary; each file tests one stage or one property.
file(GLOB TESSERA_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(tessera_tests ${TESSERA_TEST_SOURCES} test_util.cpp lighting_reference.cpp)
target_include_directories(tessera_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(tessera_tests PRIVATE ${TESSERA_TEST_OPTIMIZE})
# libsquish's decoder is the BC1/BC3 decoders' oracle (texture_compress_test.cpp).
target_include_directories(tessera_tests SYSTEM PRIVATE ${SQUISH_INCLUDE_DIR})
target_link_libraries(tessera_tests PRIVATE tessera GTest::gtest GTest::gtest_main fmt::fmt
  nlohmann_json::nlohmann_json TBB::tbb PNG::PNG JPEG::JPEG ZLIB::ZLIB OpenEXR::OpenEXR
  ${SQUISH_LIBRARY})
target_compile_definitions(tessera_tests PRIVATE
  TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TESSERA_CLI="$<TARGET_FILE:tessera_cli>")
add_dependencies(tessera_tests tessera_cli)
if(Python_Interpreter_FOUND)
  target_compile_definitions(tessera_tests PRIVATE TESSERA_PYTHON3="${Python_EXECUTABLE}")
endif()
gtest_discover_tests(tessera_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The installed package works for a project outside this tree (skipped under the sanitizers: the
# consumer would need the same flags).
if(NOT TESSERA_SANITIZE)
  add_test(NAME InstallConsumer.FindPackageBuildsAndRuns
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(InstallConsumer.FindPackageBuildsAndRuns PROPERTIES TIMEOUT 300)
endif()

# tessera report's page, loaded in headless Chromium (Debian's chromium), when it is installed.
find_program(TESSERA_CHROMIUM chromium)
if(TESSERA_CHROMIUM AND NOT TESSERA_SANITIZE)
  add_test(NAME ReportPage.LoadsInChromiumWithItsCharts
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_page_test.sh $<TARGET_FILE:tessera_cli>
      ${TESSERA_CHROMIUM} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/report_page)
  set_tests_properties(ReportPage.LoadsInChromiumWithItsCharts PROPERTIES TIMEOUT 300)
endif()

# Differential tests against Mesa's llvmpipe (built when OSMesa is installed).
# The differential suite compares images with llvmpipe: the Release build's test. The sanitizer
# build leaves it out; its tests (tessera_tests) run the same stages over the same gallery
# scenes, and the suite's compiles and llvmpipe's runs under the sanitizers cost minutes.
if(NOT TESSERA_SANITIZE)
  add_subdirectory(reference)
endif()

# The fuzz targets' inputs replayed without libFuzzer (tests/fuzz/replay_main.cpp): the seed
# corpora and every input a fuzzer found a crash with (tests/fuzz/regressions/TARGET), under this
# build's compiler and sanitizers. regressions/raster-open (and -huge, for the target without its
# hold on coordinates) holds findings in the raster half not yet fixed there: replayed by disabled
# tests until they are (docs/testing.md).
set(TESSERA_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
foreach(t scene obj gltf png jpeg raster ktx2)
  set(src ${TESSERA_FUZZ_DIR}/fuzz_${t}.cpp)
  if(t STREQUAL "png" OR t STREQUAL "jpeg")
    set(src ${TESSERA_FUZZ_DIR}/fuzz_texture.cpp)
  endif()
  add_executable(replay_${t} ${src} ${TESSERA_FUZZ_DIR}/replay_main.cpp)
  target_compile_options(replay_${t} PRIVATE ${TESSERA_WARNINGS} ${TESSERA_TEST_OPTIMIZE})
  target_link_libraries(replay_${t} PRIVATE tessera)
  target_compile_definitions(replay_${t} PRIVATE TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(t STREQUAL "png")
    target_compile_definitions(replay_${t} PRIVATE TESSERA_FUZZ_PNG)
  endif()
  set(inputs ${TESSERA_FUZZ_DIR}/corpus/${t})
  if(EXISTS ${TESSERA_FUZZ_DIR}/regressions/${t})
    list(APPEND inputs ${TESSERA_FUZZ_DIR}/regressions/${t})
  endif()
  add_test(NAME FuzzReplay.${t} COMMAND replay_${t} ${inputs})
  set_tests_properties(FuzzReplay.${t} PROPERTIES TIMEOUT 300)
endforeach()
