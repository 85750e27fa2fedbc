cmake_minimum_required(VERSION 3.25)
project(tessera VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(TESSERA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TESSERA_BUILD_TESTS "Build the test suite" ON)
option(TESSERA_BUILD_BENCH "Build the benchmarks" ON)
option(TESSERA_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; docs/testing.md)" OFF)
option(TESSERA_PYTHON "Build the Python module (pybind11) when pybind11 is found" ON)
option(TESSERA_REQUIRE_REFERENCE
  "Fail to configure without OSMesa, so that the differential tests cannot vanish (scripts/test.sh)" OFF)

include(GNUInstallDirs)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(TBB REQUIRED)
find_package(hwy REQUIRED)
# OpenEXR (libopenexr-dev) writes the float depth output beside its .npy (src/core/exr_io.cpp).
find_package(OpenEXR CONFIG REQUIRED)
find_package(Threads REQUIRED)
# tinygltf (libtinygltf-dev) is compiled into the library from its header
# (src/scene/tiny_gltf_impl.cpp), so that its hooks are tessera's and the fuzzers instrument it.
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
# libsquish (libsquish-dev) encodes BC1 and BC3 blocks at load time (src/scene/texture_encode.cpp).
# Debian ships no CMake config for it; linked by path, so that the installed package's consumers
# link it too.
find_path(SQUISH_INCLUDE_DIR squish.h REQUIRED)
find_library(SQUISH_LIBRARY squish REQUIRED)

# Warnings on; floating-point contraction off so that a build with or without FMA gives the same
# bits (the determinism tests compare images bit for bit). -fno-trapping-math: tessera never
# unmasks floating-point exceptions, and without the flag GCC keeps every float-to-int conversion
# scalar (a conversion "might trap"), which leaves the frame buffer's quantization and the raster
# loops unvectorized; it permits no reassociation, so the bits stay the same. -fno-math-errno:
# tessera never reads errno after a math function, and with it sqrt is one instruction (scalar or
# vector) instead of a call guarded for negative arguments; results are unchanged.
set(TESSERA_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
add_compile_options(-ffp-contract=off -fno-trapping-math -fno-math-errno)
if(TESSERA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # The sanitizer build checks memory and undefined behaviour; that every SIMD target gives the
  # scalar reference's bits is the Release build's test. So it compiles the kernels only for the
  # target this machine runs (the widest it has, whose lanes reach furthest past a row) beside
  # the portable fallback: each further x86 target costs a minute of compiling under the
  # sanitizers and would never run here.
  set(_cpu_flags "")
  if(EXISTS /proc/cpuinfo)
    file(STRINGS /proc/cpuinfo _cpu_flags REGEX "^flags" LIMIT_COUNT 1)
  endif()
  if(_cpu_flags MATCHES " avx512f " AND _cpu_flags MATCHES " avx512bw "
     AND _cpu_flags MATCHES " avx512dq " AND _cpu_flags MATCHES " avx512vl ")
    set(_hwy_off "HWY_SSSE3|HWY_SSE4|HWY_AVX2")
  elseif(_cpu_flags MATCHES " avx2 ")
    set(_hwy_off "HWY_SSSE3|HWY_SSE4|HWY_AVX3")
  else()
    set(_hwy_off "HWY_SSSE3|HWY_AVX2|HWY_AVX3")
  endif()
  message(STATUS "Sanitizer build: Highway targets left out: ${_hwy_off}")
  add_compile_definitions("HWY_DISABLED_TARGETS=(${_hwy_off})")
endif()
# libFuzzer's coverage instrumentation for everything built; the fuzz targets link its driver.
if(TESSERA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TESSERA_FUZZ needs clang (CXX=clang++): libFuzzer is part of clang")
  endif()
  # Only the library (what the fuzzers explore) and the fuzz targets: the CLI and the tests have
  # no use for the coverage callbacks, which cost their compiles a sixth more.
  set(TESSERA_FUZZ_INSTRUMENT -fsanitize=fuzzer-no-link)
endif()

# The test programs' own code is light beside the library it calls, which does the rendering, but
# gtest's macros make it slow to compile: at -O1, and at -O0 under the sanitizers (the library
# keeps its level), the tests build in about 60% of the time. tests/ and tests/reference use it.
set(TESSERA_TEST_OPTIMIZE "")
if(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  if(TESSERA_SANITIZE)
    set(TESSERA_TEST_OPTIMIZE -O0)
  else()
    set(TESSERA_TEST_OPTIMIZE -O1)
  endif()
endif()

# One stage, one file: every .cpp under src/ belongs to the library.
file(GLOB_RECURSE TESSERA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tessera ${TESSERA_SOURCES})
add_library(tessera::tessera ALIAS tessera)
target_include_directories(tessera
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(tessera PRIVATE ${TESSERA_WARNINGS} ${TESSERA_FUZZ_INSTRUMENT})
target_include_directories(tessera SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR} ${SQUISH_INCLUDE_DIR})
# Third-party code: its warnings are not ours to fix.
set_source_files_properties(src/scene/tiny_gltf_impl.cpp PROPERTIES COMPILE_OPTIONS "-w")
target_link_libraries(tessera
  PUBLIC glm::glm
  PRIVATE nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader fmt::fmt PNG::PNG JPEG::JPEG TBB::tbb
    Threads::Threads hwy::hwy OpenEXR::OpenEXR ${SQUISH_LIBRARY})
set_target_properties(tessera PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(tessera_cli app/main.cpp app/commands.cpp app/frames.cpp
  app/batch.cpp app/report.cpp app/report_html.cpp app/compare.cpp)
set_target_properties(tessera_cli PROPERTIES OUTPUT_NAME tessera)
target_compile_options(tessera_cli PRIVATE ${TESSERA_WARNINGS})
target_link_libraries(tessera_cli PRIVATE tessera CLI11::CLI11 fmt::fmt)

add_executable(hello_tessera examples/hello_tessera.cpp)
target_link_libraries(hello_tessera PRIVATE tessera)

# Python: Debian's interpreter, for which python3-numpy and python3-pytest are installed, rather
# than one earlier on PATH (pyenv and the like) without them; -DPython_EXECUTABLE=... chooses
# another. The tests use it to read .npy files with NumPy; the module (python/) is not built under
# the sanitizers, whose runtime the interpreter would have to load first.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python COMPONENTS Interpreter Development.Module)
set(TESSERA_BUILD_PYTHON OFF)
if(TESSERA_PYTHON AND NOT TESSERA_SANITIZE)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND AND Python_Development.Module_FOUND)
    set(TESSERA_BUILD_PYTHON ON)
  else()
    message(STATUS "pybind11 or Python development files not found: no Python module "
      "(scripts/setup-debian.sh installs pybind11-dev and python3-dev)")
  endif()
endif()

if(TESSERA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TESSERA_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(TESSERA_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(TESSERA_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# Install the library with a package config so that find_package(tessera) works for others.
include(CMakePackageConfigHelpers)
install(TARGETS tessera EXPORT tesseraTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS tessera_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/tessera DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT tesseraTargets NAMESPACE tessera:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tessera)
configure_package_config_file(cmake/tesseraConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tesseraConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tessera)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tesseraConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tesseraConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/tesseraConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tessera)
