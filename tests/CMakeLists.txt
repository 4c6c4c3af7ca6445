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
  point_cache_test
  simulation_test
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
  stage_team_test
  stability_test
  xpbd_test
  self_collision_check_test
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
# the xpbd test reaches the solver's internal sweeps (core/src/xpbd), the
# baseline SIMD target's copy (core/src/simd_target.h)
target_include_directories(xpbd_test PRIVATE ${CMAKE_SOURCE_DIR}/core/src)
# the spatial hash test calls the key kernel (core/src/hash_keys.h) under every SIMD target
target_include_directories(spatial_hash_test PRIVATE ${CMAKE_SOURCE_DIR}/core/src)
string(TOUPPER ${CLOTHSIM_SIMD_BASELINE_TARGET} baseline_macro)
target_compile_definitions(xpbd_test PRIVATE CLOTHSIM_SIMD_TARGET_${baseline_macro})
# The determinism test once per SIMD target listed (run with CLOTHSIM_SIMD=NAME;
# "default" runs without it: the target the library picks).
set(CLOTHSIM_DETERMINISM_SIMD_TARGETS default CACHE STRING "SIMD targets the determinism test runs under")
add_executable(determinism_test determinism_test.cpp)
target_link_libraries(determinism_test PRIVATE clothsim_core test_support clothsim_options GTest::gtest_main)
foreach(target ${CLOTHSIM_DETERMINISM_SIMD_TARGETS})
  set(env "${TEST_ENV}")
  if(NOT target STREQUAL "default")
    list(APPEND env "CLOTHSIM_SIMD=${target}")
  endif()
  gtest_discover_tests(determinism_test DISCOVERY_TIMEOUT 60 TEST_PREFIX "${target}/"
    PROPERTIES ENVIRONMENT "${env}" LABELS core TIMEOUT 900)
endforeach()

# GCC 12 warns inside its own AVX-512 intrinsics where Eigen's eigen solver inlines them
set_source_files_properties(stability_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)

# The clothsim binary under each SIMD target, and on emulated AVX2 and SSE4.2
# processors (qemu-user; skipped without it): the same bits everywhere.
# Labelled slow: the sanitizer suite leaves it out (qemu-user running an
# AddressSanitizer binary maps its whole shadow memory: over 20 GB).
add_test(NAME simd_targets_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/simd_targets_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(simd_targets_test PROPERTIES
  ENVIRONMENT "${TEST_ENV}" LABELS slow TIMEOUT 600 SKIP_RETURN_CODE 77)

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

# The Python module's pytest suite (tests/python), one ctest entry (writing no
# __pycache__ into the source tree).
if(TARGET clothsim_python)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, pytest"
    RESULT_VARIABLE python_test_modules_missing OUTPUT_QUIET ERROR_QUIET)
  if(python_test_modules_missing)
    message(STATUS "clothsim: no Python tests (needs python3-numpy and python3-pytest: scripts/install-deps.sh test)")
  else()
    add_test(NAME python_module
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python_module PROPERTIES LABELS core TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;CLOTHSIM_BINARY=$<TARGET_FILE:clothsim>;CLOTHSIM_SCENE_DIR=${CMAKE_SOURCE_DIR}/scene;OMP_WAIT_POLICY=passive")
  endif()
endif()

# The installed CMake package, used from a project outside the tree
# (tests/package). Not under the sanitizers: the consumer would need their
# runtime, and the library it links is the code the rest of the suite tests.
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_test(NAME cmake_package
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_test
      -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DCLOTHSIM=$<TARGET_FILE:clothsim>
      -DPYTHON=$<$<TARGET_EXISTS:clothsim_python>:${Python3_EXECUTABLE}>
      -P ${CMAKE_CURRENT_SOURCE_DIR}/package/package_test.cmake)
  set_tests_properties(cmake_package PROPERTIES LABELS core TIMEOUT 900)
endif()

# The point caches played by Blender's Mesh Cache modifier (tests/blender);
# skipped, with a message, when blender is not installed.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME point_cache_blender
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/blender/point_cache_blender_test.py
      $<TARGET_FILE:clothsim> ${CMAKE_SOURCE_DIR}/scene/sphere.json ${CMAKE_CURRENT_BINARY_DIR}/blender_test)
  set_tests_properties(point_cache_blender PROPERTIES LABELS core TIMEOUT 900 SKIP_RETURN_CODE 77)
endif()

# The browser build compared with this one, and its page in headless Chromium
# (tests/web); not under the sanitizers, which would only slow the native side.
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_subdirectory(web)
endif()
