# Reliability tests: hostile inputs and outputs through the clothsim
# binary, the fuzzer's crash inputs, and the soak (label `soak`, not in the
# default run: ctest -L soak).
find_package(nlohmann_json 3.10 REQUIRED)

set(RELIABILITY_DEFS
  CLOTHSIM_RELIABILITY_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  CLOTHSIM_FUZZ_CORPUS="${CMAKE_SOURCE_DIR}/fuzz/corpus")

add_library(reliability_support STATIC cli_process.cpp)
target_include_directories(reliability_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(reliability_support PRIVATE clothsim_options)

# The binary as a user runs it.
add_executable(headless_reliability_test headless_reliability_test.cpp)
target_link_libraries(headless_reliability_test PRIVATE reliability_support clothsim_core test_support
  clothsim_options nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(headless_reliability_test PRIVATE ${RELIABILITY_DEFS})
add_dependencies(headless_reliability_test clothsim)
gtest_discover_tests(headless_reliability_test DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "CLOTHSIM_BINARY=$<TARGET_FILE:clothsim>" LABELS reliability TIMEOUT 300)

# The scene loader in-process on the fuzzer's crash inputs and seed corpus.
add_executable(scene_fuzz_regression_test scene_fuzz_regression_test.cpp)
target_link_libraries(scene_fuzz_regression_test PRIVATE clothsim_core clothsim_options GTest::gtest_main)
target_compile_definitions(scene_fuzz_regression_test PRIVATE ${RELIABILITY_DEFS})
gtest_discover_tests(scene_fuzz_regression_test DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS reliability TIMEOUT 300)

# Ten simulated minutes of selfCollision and sphere each (minutes of wall time).
add_executable(soak_test soak_test.cpp)
target_link_libraries(soak_test PRIVATE clothsim_core test_support clothsim_options GTest::gtest_main)
gtest_discover_tests(soak_test DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS soak TIMEOUT 1800
  ENVIRONMENT "CLOTHSIM_SCENE_DIR=${CMAKE_SOURCE_DIR}/scene")

# --export-pc2 / --export-mdd through the binary (point caches: docs/capture.md).
add_executable(point_cache_cli_test point_cache_cli_test.cpp)
target_link_libraries(point_cache_cli_test PRIVATE reliability_support clothsim_options GTest::gtest_main)
add_dependencies(point_cache_cli_test clothsim)
gtest_discover_tests(point_cache_cli_test DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "CLOTHSIM_BINARY=$<TARGET_FILE:clothsim>" LABELS reliability TIMEOUT 300)
