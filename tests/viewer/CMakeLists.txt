# Viewer tests. The unit tests need no window; the window tests run the real
# binary under xvfb-run with Mesa's software OpenGL and check its screenshots.
set(VIEWER_UNIT_TESTS camera_test key_script_test mesh_buffers_test sim_session_test picking_test
  mouse_script_test sim_session_input_test light_view_test capture_test frame_pacer_test
  state_history_test)
foreach(t ${VIEWER_UNIT_TESTS})
  add_executable(viewer_${t} ${t}.cpp)
  target_link_libraries(viewer_${t} PRIVATE clothsim_viewer_logic clothsim_options GTest::gtest_main)
  gtest_discover_tests(viewer_${t} TEST_PREFIX "viewer." DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "CLOTHSIM_SCENE_DIR=${CMAKE_SOURCE_DIR}/scene" LABELS viewer)
endforeach()

# The generated textures: patterns, and the PNGs make_textures writes.
add_executable(viewer_texture_patterns_test texture_patterns_test.cpp)
target_link_libraries(viewer_texture_patterns_test PRIVATE clothsim_texture_patterns clothsim_options
  GTest::gtest_main PkgConfig::STB)
add_dependencies(viewer_texture_patterns_test make_textures)
target_compile_definitions(viewer_texture_patterns_test PRIVATE MAKE_TEXTURES="$<TARGET_FILE:make_textures>")
gtest_discover_tests(viewer_texture_patterns_test TEST_PREFIX "viewer." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS viewer)

find_program(XVFB_RUN xvfb-run)
add_executable(viewer_window_test window_test.cpp png_image.cpp)
target_link_libraries(viewer_window_test PRIVATE clothsim_viewer_logic clothsim_options GTest::gtest_main PkgConfig::STB)
add_dependencies(viewer_window_test clothsim)
target_compile_definitions(viewer_window_test PRIVATE
  CLOTHSIM_BINARY="$<TARGET_FILE:clothsim>"
  CLOTHSIM_SCENE_DIR="${CMAKE_SOURCE_DIR}/scene"
  CLOTHSIM_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/window_test_out"
  CLOTHSIM_XVFB_RUN="${XVFB_RUN}")
# Each test starts its own Xvfb (xvfb-run -a); the lock keeps two from racing
# for the same display number and llvmpipe from fighting over the two cores.
gtest_discover_tests(viewer_window_test TEST_PREFIX "viewer." DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 60 RESOURCE_LOCK xvfb LABELS viewer)

# Pacing, framing and history in a real window (playback_test.cpp).
add_executable(viewer_playback_test playback_test.cpp viewer_process.cpp png_image.cpp)
target_link_libraries(viewer_playback_test PRIVATE clothsim_options GTest::gtest_main PkgConfig::STB
  nlohmann_json::nlohmann_json)
add_dependencies(viewer_playback_test clothsim)
target_compile_definitions(viewer_playback_test PRIVATE
  CLOTHSIM_BINARY="$<TARGET_FILE:clothsim>"
  CLOTHSIM_SCENE_DIR="${CMAKE_SOURCE_DIR}/scene"
  CLOTHSIM_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/window_test_out"
  CLOTHSIM_XVFB_RUN="${XVFB_RUN}")
gtest_discover_tests(viewer_playback_test TEST_PREFIX "viewer." DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 60 RESOURCE_LOCK xvfb LABELS viewer)
