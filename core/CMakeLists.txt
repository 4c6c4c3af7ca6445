# The files with the step's hot loops, compiled once per SIMD target
# (src/simd_target.h) and chosen from at run time (src/simd_dispatch.cpp):
# a new kernel file is one more line here, its code between
# CLOTHSIM_SIMD_BEGIN and CLOTHSIM_SIMD_END.
set(CLOTHSIM_KERNEL_SOURCES
  src/step.cpp
  src/provot.cpp
  src/fused_forces.cpp
  src/point_self_collision.cpp
  src/hash_keys.cpp
  src/simd_kernels.cpp
)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(CLOTHSIM_SIMD_TARGETS avx512 avx2 sse4 sse2)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|ARM64)$")
  set(CLOTHSIM_SIMD_TARGETS neon)
else()
  set(CLOTHSIM_SIMD_TARGETS scalar)
endif()

# The simulation library: no graphics, no window. Only scene_loader.cpp sees the JSON library.
add_library(clothsim_core
  src/cloth_model.cpp
  src/cloth_state.cpp
  src/sim_params.cpp
  src/spatial_hash.cpp
  src/simd_dispatch.cpp
  src/spin_barrier.cpp
  src/wind.cpp
  src/cloth_metrics.cpp
  src/cloth_mesh.cpp
  src/obj_export.cpp
  src/obj_sequence.cpp
  src/atomic_file.cpp
  src/scene_loader.cpp
  src/bvh.cpp
  src/obj_loader.cpp
  src/mesh_collider.cpp
  src/tearing.cpp
  src/triangle_collision.cpp
  src/robust_self_collision.cpp
  src/crossings.cpp
  src/motion.cpp
  src/shading.cpp
  src/stability.cpp
)
target_include_directories(clothsim_core PUBLIC include)
target_link_libraries(clothsim_core
  PUBLIC Eigen3::Eigen
  PRIVATE clothsim_options nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)

foreach(simd_target IN LISTS CLOTHSIM_SIMD_TARGETS)
  string(TOUPPER ${simd_target} simd_macro)
  add_library(clothsim_kernels_${simd_target} OBJECT ${CLOTHSIM_KERNEL_SOURCES})
  target_compile_definitions(clothsim_kernels_${simd_target} PRIVATE CLOTHSIM_SIMD_TARGET_${simd_macro})
  target_include_directories(clothsim_kernels_${simd_target} PRIVATE include)
  target_link_libraries(clothsim_kernels_${simd_target}
    PRIVATE clothsim_options Eigen3::Eigen OpenMP::OpenMP_CXX)
  # position-independent, so a shared library (the Python module) can take the objects
  set_target_properties(clothsim_kernels_${simd_target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_sources(clothsim_core PRIVATE $<TARGET_OBJECTS:clothsim_kernels_${simd_target}>)
endforeach()
