cmake_minimum_required(VERSION 3.25)
project(clothsim VERSION 1.0.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CLOTHSIM_BUILD_VIEWER "Build the OpenGL viewer (needs GLFW, ImGui, libepoxy)" ON)
option(CLOTHSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CLOTHSIM_BUILD_BENCH "Build the benchmarks" ON)
option(CLOTHSIM_NATIVE "Compile everything for this machine's CPU (-march=native): the binary then runs only on such CPUs; the default build picks its SIMD target at run time (core/src/simd_target.h)" OFF)
option(CLOTHSIM_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(CLOTHSIM_BUILD_PYTHON "Build the Python module when python3-dev and pybind11 are installed" ON)
# The browser build (emcmake cmake; docs/web.md): the core and the viewer to WebAssembly.
option(CLOTHSIM_WEB "Build the viewer page for the browser (under emcmake)" OFF)

include(CheckCXXCompilerFlag)
if(CLOTHSIM_NATIVE)
  check_cxx_compiler_flag(-march=native CLOTHSIM_HAS_MARCH_NATIVE)
endif()

if(CLOTHSIM_WEB)
  include(cmake/web_dependencies.cmake)  # the same targets from Debian's headers, for emscripten
else()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(nlohmann_json 3.10 REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
endif()
include(GNUInstallDirs)

# Warnings and optimisation shared by every target of the project.
add_library(clothsim_options INTERFACE)
# -ffp-contract=off: no fused multiply-add contraction, so vectorised and scalar
# code round identically and the fast step matches the reference bit for bit.
# -fno-math-errno: sqrt is then one instruction the loops can vectorise (nothing reads errno).
# -fno-trapping-math: lets floor() and float-to-int conversions vectorise; no rounding changes.
# -Wno-missing-field-initializers: shapes are aggregates whose trailing members
# (friction, motion) have defaults; leaving them out in {origin, radius} means those.
# -Wno-psabi: below AVX-512 (the avx2, sse4 and sse2 kernel targets) the
# compilers note that an 8-lane vector (core/src/lanes.h) returned by value
# changes the ABI; those functions are all inline within one file, so no call
# crosses that ABI.
target_compile_options(clothsim_options INTERFACE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers -Wno-psabi
  -ffp-contract=off -fno-math-errno
  -fno-trapping-math
  $<$<CONFIG:Release>:-O3>)
if(CLOTHSIM_NATIVE AND CLOTHSIM_HAS_MARCH_NATIVE)
  target_compile_options(clothsim_options INTERFACE -march=native)
endif()

# Data (scenes, shaders) is copied next to the binary so it finds it from its own location.
set(CLOTHSIM_DATA_STAMP ${CMAKE_BINARY_DIR}/data.stamp)
file(GLOB CLOTHSIM_DATA_FILES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/scene/* ${CMAKE_SOURCE_DIR}/shaders/*)
add_custom_command(OUTPUT ${CLOTHSIM_DATA_STAMP}
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_SOURCE_DIR}/scene ${CMAKE_BINARY_DIR}/scene
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_SOURCE_DIR}/shaders ${CMAKE_BINARY_DIR}/shaders
  COMMAND ${CMAKE_COMMAND} -E touch ${CLOTHSIM_DATA_STAMP}
  DEPENDS ${CLOTHSIM_DATA_FILES}
  COMMENT "Copying scene/ and shaders/ next to the binary")
add_custom_target(clothsim_data ALL DEPENDS ${CLOTHSIM_DATA_STAMP})

add_subdirectory(core)
if(CLOTHSIM_WEB)
  add_subdirectory(texture_generator)
  add_subdirectory(viewer)
  add_subdirectory(web)  # the page, its data and the node driver; nothing else is built for the web
  return()
endif()
if(CLOTHSIM_BUILD_VIEWER)
  add_subdirectory(texture_generator)  # writes build/textures/
  add_subdirectory(viewer)
endif()
add_subdirectory(cli)
if(CLOTHSIM_BUILD_PYTHON)
  include(cmake/python.cmake)
endif()

if(CLOTHSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CLOTHSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(CLOTHSIM_FUZZ)
  add_subdirectory(fuzz)
endif()

install(TARGETS clothsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY scene shaders DESTINATION ${CMAKE_INSTALL_DATADIR}/clothsim)
if(CLOTHSIM_BUILD_VIEWER)
  install(DIRECTORY ${CMAKE_BINARY_DIR}/textures DESTINATION ${CMAKE_INSTALL_DATADIR}/clothsim)
endif()
include(cmake/package.cmake)  # clothsimConfig.cmake, clothsim.pc, the library and its headers
