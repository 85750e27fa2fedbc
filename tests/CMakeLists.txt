find_package(GTest REQUIRED)
include(GoogleTest)
# Tests sit in one binary; each file tests one stage or one property.
file(GLOB TESSERA_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(tessera_tests ${TESSERA_TEST_SOURCES} test_util.cpp lighting_reference.cpp)
target_include_directories(tessera_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tessera_tests PRIVATE tessera GTest::gtest GTest::gtest_main fmt::fmt
  nlohmann_json::nlohmann_json TBB::tbb PNG::PNG JPEG::JPEG ZLIB::ZLIB)
target_compile_definitions(tessera_tests PRIVATE
  TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TESSERA_CLI="$<TARGET_FILE:tessera_cli>")
add_dependencies(tessera_tests tessera_cli)
gtest_discover_tests(tessera_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The installed package works for a project outside this tree (skipped under the sanitizers: the
# consumer would need the same flags).
if(NOT TESSERA_SANITIZE)
  add_test(NAME InstallConsumer.FindPackageBuildsAndRuns
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(InstallConsumer.FindPackageBuildsAndRuns PROPERTIES TIMEOUT 300)
endif()

# Differential tests against Mesa's llvmpipe (built when OSMesa is installed).
add_subdirectory(reference)
