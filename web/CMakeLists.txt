# The browser build (CLOTHSIM_WEB, docs/web.md): the page, the viewer and core
# compiled to WebAssembly with its data preloaded, and the node driver that
# scripts/test-web.sh compares with the native library.
set(CLOTHSIM_WEB_SITE_DIR ${CMAKE_BINARY_DIR}/site CACHE PATH "Where index.html, .js, .wasm and .data are written")

# emscripten's node runs the build-time tools: the real file system, one .js file
# (node 20's fetch cannot read a .wasm file beside it)
set(CLOTHSIM_NODE_TOOL_LINK_OPTIONS -sNODERAWFS=1 -sSINGLE_FILE=1 -sALLOW_MEMORY_GROWTH=1 -sEXIT_RUNTIME=1)
target_link_options(make_textures PRIVATE ${CLOTHSIM_NODE_TOOL_LINK_OPTIONS})

add_executable(clothsim_position_dump position_dump.cpp)
target_link_libraries(clothsim_position_dump PRIVATE clothsim_core clothsim_options)
target_link_options(clothsim_position_dump PRIVATE ${CLOTHSIM_NODE_TOOL_LINK_OPTIONS})
set_target_properties(clothsim_position_dump PROPERTIES OUTPUT_NAME clothsim-position-dump SUFFIX .js)

add_executable(clothsim_web main.cpp)
target_link_libraries(clothsim_web PRIVATE clothsim_viewer clothsim_options)
add_dependencies(clothsim_web clothsim_data clothsim_textures)
# the scenes, shaders and textures as one .data file the page fetches before main()
set(preload)
foreach(dir scene shaders textures)
  list(APPEND preload "SHELL:--preload-file ${CMAKE_BINARY_DIR}/${dir}@/clothsim/${dir}")
endforeach()
# webgl_state_cache.js runs before the viewer: the GL state ImGui reads back each frame, kept in the page
set(webgl_state_cache ${CMAKE_CURRENT_SOURCE_DIR}/webgl_state_cache.js)
target_link_options(clothsim_web PRIVATE ${preload} -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=64MB
  -sEXPORTED_RUNTIME_METHODS=FS "SHELL:--pre-js ${webgl_state_cache}")
set_target_properties(clothsim_web PROPERTIES OUTPUT_NAME index SUFFIX .js
  RUNTIME_OUTPUT_DIRECTORY ${CLOTHSIM_WEB_SITE_DIR}
  LINK_DEPENDS "${CLOTHSIM_DATA_STAMP};${webgl_state_cache}")
add_custom_command(TARGET clothsim_web POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/index.html ${CLOTHSIM_WEB_SITE_DIR}/index.html
  COMMENT "Copying index.html next to the page's script")
