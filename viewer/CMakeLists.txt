# The interactive viewer: GLFW window, OpenGL 3.3 core via libepoxy,
# Dear ImGui panel. Two libraries:
#   clothsim_viewer_logic  camera maths, key scripts, CPU-side mesh buffers, the
#                          simulation session: no GL, unit-tested without a window
#   clothsim_viewer        the window, renderer, shaders, panel and screenshots
# (the browser build defines the same targets: cmake/web_dependencies.cmake)
if(NOT CLOTHSIM_WEB)
  pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
  pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
endif()

add_library(clothsim_viewer_logic STATIC
  src/camera.cpp
  src/picking.cpp
  src/key_script.cpp
  src/mouse_script.cpp
  src/mesh_buffers.cpp
  src/sim_session.cpp
  src/sim_session_input.cpp
  src/light_view.cpp
  src/capture.cpp
  src/frame_pacer.cpp
  src/state_history.cpp
)
target_include_directories(clothsim_viewer_logic PUBLIC include PRIVATE src)
target_link_libraries(clothsim_viewer_logic PUBLIC clothsim_core PRIVATE clothsim_options)

# Debian ships the ImGui backends as example sources, sometimes gzipped: copy or
# decompress them into the build tree at configure time.
set(IMGUI_BACKEND_SRC_DIR /usr/share/doc/libimgui-dev/examples/backends CACHE PATH
    "Directory holding imgui_impl_glfw.cpp and imgui_impl_opengl3.cpp (or .cpp.gz)")
set(IMGUI_BACKEND_SOURCES)
foreach(backend imgui_impl_glfw imgui_impl_opengl3)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/imgui_backends/${backend}.cpp)
  if(EXISTS ${IMGUI_BACKEND_SRC_DIR}/${backend}.cpp)
    configure_file(${IMGUI_BACKEND_SRC_DIR}/${backend}.cpp ${out} COPYONLY)
  elseif(EXISTS ${IMGUI_BACKEND_SRC_DIR}/${backend}.cpp.gz)
    find_program(GZIP_EXECUTABLE gzip REQUIRED)
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/imgui_backends)
    execute_process(COMMAND ${GZIP_EXECUTABLE} -dc ${IMGUI_BACKEND_SRC_DIR}/${backend}.cpp.gz
                    OUTPUT_FILE ${out} RESULT_VARIABLE gz_result)
    if(NOT gz_result EQUAL 0)
      message(FATAL_ERROR "cannot decompress ${IMGUI_BACKEND_SRC_DIR}/${backend}.cpp.gz")
    endif()
  else()
    message(FATAL_ERROR "ImGui backend ${backend}.cpp not found in ${IMGUI_BACKEND_SRC_DIR} "
                        "(install libimgui-dev or set IMGUI_BACKEND_SRC_DIR)")
  endif()
  list(APPEND IMGUI_BACKEND_SOURCES ${out})
endforeach()
if(CLOTHSIM_WEB)
  # WebGL 2 is GLES 3.0: the backend's own ES 3 path
  set_source_files_properties(${IMGUI_BACKEND_SOURCES} PROPERTIES
    COMPILE_DEFINITIONS IMGUI_IMPL_OPENGL_ES3 COMPILE_OPTIONS "-w")
else()
  # The OpenGL backend uses libepoxy's declarations instead of its bundled loader.
  set_source_files_properties(${IMGUI_BACKEND_SOURCES} PROPERTIES
    COMPILE_DEFINITIONS IMGUI_IMPL_OPENGL_LOADER_CUSTOM
    COMPILE_OPTIONS "-include;epoxy/gl.h;-w")
endif()

add_library(clothsim_viewer STATIC
  src/viewer.cpp
  src/app.cpp
  src/app_mouse.cpp
  src/window.cpp
  src/renderer.cpp
  src/shader_program.cpp
  src/panel.cpp
  src/screenshot.cpp
  src/texture.cpp
  src/shadow_map.cpp
  src/browser_page.cpp
  ${IMGUI_BACKEND_SOURCES}
)
target_include_directories(clothsim_viewer PUBLIC include PRIVATE src)
if(NOT CLOTHSIM_WEB)
  target_include_directories(clothsim_viewer PRIVATE /usr/include/imgui/backends)
endif()
target_link_libraries(clothsim_viewer
  PUBLIC clothsim_core
  PRIVATE clothsim_viewer_logic clothsim_options PkgConfig::GLFW3 PkgConfig::EPOXY PkgConfig::IMGUI
          PkgConfig::STB nlohmann_json::nlohmann_json)
