# libFuzzer targets (docs/testing.md): one per parser and one for the raster core, each linked
# with libFuzzer's driver. Built with -DTESSERA_FUZZ=ON under clang; scripts/test.sh runs each
# briefly, scripts/fuzz.sh for as long as asked.
set(TESSERA_FUZZ_TARGETS fuzz_scene fuzz_obj fuzz_gltf fuzz_png fuzz_jpeg fuzz_raster fuzz_ktx2)
add_executable(fuzz_scene fuzz_scene.cpp)
add_executable(fuzz_obj fuzz_obj.cpp)
add_executable(fuzz_gltf fuzz_gltf.cpp)
add_executable(fuzz_png fuzz_texture.cpp)
target_compile_definitions(fuzz_png PRIVATE TESSERA_FUZZ_PNG)
add_executable(fuzz_jpeg fuzz_texture.cpp)
add_executable(fuzz_raster fuzz_raster.cpp)
add_executable(fuzz_ktx2 fuzz_ktx2.cpp)
foreach(t ${TESSERA_FUZZ_TARGETS})
  target_compile_options(${t} PRIVATE ${TESSERA_WARNINGS} ${TESSERA_FUZZ_INSTRUMENT})
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${t} PRIVATE tessera)
  target_compile_definitions(${t} PRIVATE TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
add_custom_target(fuzz_targets DEPENDS ${TESSERA_FUZZ_TARGETS})
