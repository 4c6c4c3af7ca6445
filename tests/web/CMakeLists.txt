# The browser build against this one (docs/web.md). scripts/build-web.sh makes
# build-web/; without it (or without node, chromium-headless-shell) these skip.
set(CLOTHSIM_WEB_DIR ${CMAKE_SOURCE_DIR}/build-web CACHE PATH "The browser build (scripts/build-web.sh)")

# the same driver as the WebAssembly one, natively
add_executable(clothsim-position-dump ${CMAKE_SOURCE_DIR}/web/position_dump.cpp)
target_link_libraries(clothsim-position-dump PRIVATE clothsim_core clothsim_options)

find_package(Python3 COMPONENTS Interpreter REQUIRED)
# one simulated second of each seed scene, both solvers: the WebAssembly core's
# positions within 1e-9 m of this build's
add_test(NAME web.core_matches_native
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_positions.py
    --native $<TARGET_FILE:clothsim-position-dump>
    --wasm ${CLOTHSIM_WEB_DIR}/cmake/web/clothsim-position-dump.js
    --scene-dir ${CMAKE_SOURCE_DIR}/scene)
set_tests_properties(web.core_matches_native PROPERTIES LABELS web TIMEOUT 600 SKIP_RETURN_CODE 77
  ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")

# the page served from 127.0.0.1 in headless Chromium: it draws, and says how fast it runs
add_test(NAME web.page_in_chromium
  COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/page_test.mjs ${CLOTHSIM_WEB_DIR} ${CMAKE_CURRENT_BINARY_DIR}/page_test_out)
set_tests_properties(web.page_in_chromium PROPERTIES LABELS web TIMEOUT 300 SKIP_RETURN_CODE 77 RESOURCE_LOCK xvfb)
