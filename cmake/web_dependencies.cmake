# The browser build's dependencies (CLOTHSIM_WEB, under emcmake): the targets
# the native build gets from find_package and pkg-config, made from Debian's
# header-only packages and emscripten's own ports. Each include directory holds
# one library only: /usr/include itself would bring glibc's headers into the
# WebAssembly build.
if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "CLOTHSIM_WEB builds with emscripten: configure with emcmake cmake (scripts/build-web.sh)")
endif()

set(CLOTHSIM_WEB_INCLUDE_DIR ${CMAKE_BINARY_DIR}/web_include)
file(MAKE_DIRECTORY ${CLOTHSIM_WEB_INCLUDE_DIR})
foreach(dir nlohmann)
  if(NOT EXISTS /usr/include/${dir})
    message(FATAL_ERROR "/usr/include/${dir} is missing: install the Debian packages (scripts/install-deps.sh web)")
  endif()
  file(CREATE_LINK /usr/include/${dir} ${CLOTHSIM_WEB_INCLUDE_DIR}/${dir} SYMBOLIC)
endforeach()

# Eigen, made to sum three terms in the native build's order (web/eigen_reduction_order.h)
add_library(Eigen3::Eigen INTERFACE IMPORTED)
set_target_properties(Eigen3::Eigen PROPERTIES INTERFACE_INCLUDE_DIRECTORIES /usr/include/eigen3
  INTERFACE_COMPILE_OPTIONS "SHELL:-include ${CMAKE_SOURCE_DIR}/web/eigen_reduction_order.h")
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
set_target_properties(nlohmann_json::nlohmann_json PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${CLOTHSIM_WEB_INCLUDE_DIR})
add_library(clothsim_web_stb STATIC ${CMAKE_SOURCE_DIR}/web/stb_implementation.cpp)
target_include_directories(clothsim_web_stb SYSTEM PUBLIC /usr/include/stb)
target_compile_options(clothsim_web_stb PRIVATE -w)
add_library(PkgConfig::STB ALIAS clothsim_web_stb)
# One thread in the page: omp.h's calls answer for a team of one and the
# pragmas are not compiled (no -fopenmp), so StageTeam runs its body once
# (and a num_threads argument goes unused).
add_library(OpenMP::OpenMP_CXX INTERFACE IMPORTED)
set_target_properties(OpenMP::OpenMP_CXX PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES ${CMAKE_SOURCE_DIR}/web/omp
  INTERFACE_COMPILE_OPTIONS "-Wno-unknown-pragmas;-Wno-unused-parameter")
# emscripten's GLFW 3 and WebGL 2 (GLES 3.0) stand in for GLFW, libepoxy and the desktop GL.
add_library(PkgConfig::GLFW3 INTERFACE IMPORTED)
set_target_properties(PkgConfig::GLFW3 PROPERTIES INTERFACE_LINK_OPTIONS
  "-sUSE_GLFW=3;-sMIN_WEBGL_VERSION=2;-sMAX_WEBGL_VERSION=2")
add_library(PkgConfig::EPOXY INTERFACE IMPORTED)

# Dear ImGui from its Debian source package (scripts/build-web.sh unpacks it).
set(IMGUI_SOURCE_DIR "" CACHE PATH "The unpacked ImGui sources (imgui.cpp and backends/)")
if(NOT EXISTS ${IMGUI_SOURCE_DIR}/imgui.cpp)
  message(FATAL_ERROR "IMGUI_SOURCE_DIR='${IMGUI_SOURCE_DIR}' holds no imgui.cpp (scripts/build-web.sh fetches it)")
endif()
add_library(clothsim_web_imgui STATIC ${IMGUI_SOURCE_DIR}/imgui.cpp ${IMGUI_SOURCE_DIR}/imgui_draw.cpp
  ${IMGUI_SOURCE_DIR}/imgui_tables.cpp ${IMGUI_SOURCE_DIR}/imgui_widgets.cpp)
target_include_directories(clothsim_web_imgui SYSTEM PUBLIC ${IMGUI_SOURCE_DIR} ${IMGUI_SOURCE_DIR}/backends)
target_compile_options(clothsim_web_imgui PRIVATE -O2 -w)
add_library(PkgConfig::IMGUI ALIAS clothsim_web_imgui)
set(IMGUI_BACKEND_SRC_DIR ${IMGUI_SOURCE_DIR}/backends CACHE PATH "ImGui's backends" FORCE)

# WebAssembly SIMD (128-bit lanes): IEEE arithmetic, so the same bits as scalar
# code. The library's errors are exceptions: WebAssembly's own (emscripten
# ignores them by default, and its JavaScript ones slow every call down).
add_compile_options(-msimd128 -fwasm-exceptions)
add_link_options(-fwasm-exceptions)
