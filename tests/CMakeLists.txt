find_package(GTest REQUIRED)
include(GoogleTest)

# Unit and end-to-end tests of the core library (no graphics).
set(CORE_TESTS
  cloth_model_test
  step_test
  colliders_test
  spatial_hash_test
  self_collision_test
  provot_test
  scene_loader_test
  obj_export_test
  cloth_metrics_test
  reference_step_test
  scenes_end_to_end_test
  collider_shapes_test
  obj_loader_test
  wind_test
  tearing_test
  features_together_test
  triangle_collision_test
  crossings_test
  robust_self_collision_test
  motion_test
  spin_barrier_test
  stability_test
)
# Minutes under the sanitizers: the sanitizer run leaves these out (label slow).
set(SLOW_TESTS reference_step_test scenes_end_to_end_test robust_self_collision_test)
# ctest runs tests side by side: one OpenMP thread each, waiting without
# spinning, unless a test asks for threads itself.
set(TEST_ENV "CLOTHSIM_SCENE_DIR=${CMAKE_SOURCE_DIR}/scene;OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
foreach(t ${CORE_TESTS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE clothsim_core test_support clothsim_options GTest::gtest_main)
  set(labels core)
  if(t IN_LIST SLOW_TESTS)
    set(labels slow)
  endif()
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "${TEST_ENV}" LABELS "${labels}" TIMEOUT 900)
endforeach()
# GCC 12 warns inside its own AVX-512 intrinsics where Eigen's eigen solver inlines them
set_source_files_properties(stability_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)

# The clothsim binary under each SIMD target, and on emulated AVX2 and SSE4.2
# processors (qemu-user; skipped without it): the same bits everywhere.
add_test(NAME simd_targets_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/simd_targets_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(simd_targets_test PROPERTIES
  ENVIRONMENT "${TEST_ENV}" LABELS core TIMEOUT 600 SKIP_RETURN_CODE 77)

add_library(test_support STATIC test_support.cpp reference_step.cpp)
target_include_directories(test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_support PUBLIC clothsim_core PRIVATE clothsim_options)
target_compile_definitions(test_support PRIVATE CLOTHSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Viewer tests (real window under Xvfb) and reliability tests live in their own folders.
if(TARGET clothsim_viewer)
  add_subdirectory(viewer)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/reliability/CMakeLists.txt)
  add_subdirectory(reliability)
endif()
