# libFuzzer targets (clang only). Configure with the `fuzz` preset, which
# instruments every target for coverage and ASan + UBSan; the targets here add
# libFuzzer's main. Run them with scripts/fuzz.sh.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CLOTHSIM_FUZZ needs clang (use the `fuzz` preset: cmake --preset fuzz)")
endif()

add_executable(scene_fuzzer scene_fuzzer.cpp)
target_link_libraries(scene_fuzzer PRIVATE clothsim_core clothsim_options)
target_compile_options(scene_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(scene_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)

# The seed corpus: the shipped scenes plus the hand-written error cases in corpus/.
set(SCENE_FUZZ_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/corpus)
add_custom_target(scene_fuzzer_corpus
  COMMAND ${CMAKE_COMMAND} -E make_directory ${SCENE_FUZZ_CORPUS}
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_SOURCE_DIR}/scene ${SCENE_FUZZ_CORPUS}
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${SCENE_FUZZ_CORPUS}
  COMMENT "Seeding the scene fuzzer's corpus from scene/ and fuzz/corpus/")
add_dependencies(scene_fuzzer scene_fuzzer_corpus)
