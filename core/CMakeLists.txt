# The files with the step's hot loops, compiled once per SIMD target
# (src/simd_target.h) and chosen from at run time (src/simd_dispatch.cpp):
# a new kernel file is one more line here, its code between
# CLOTHSIM_SIMD_BEGIN and CLOTHSIM_SIMD_END.
set(CLOTHSIM_KERNEL_SOURCES
  src/step.cpp
  src/verlet_kernels.cpp
  src/provot.cpp
  src/fused_forces.cpp
  src/point_self_collision.cpp
  src/hash_keys.cpp
  src/xpbd/xpbd_step.cpp
  src/xpbd/distance_constraints.cpp
  src/simd_kernels.cpp
)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(CLOTHSIM_SIMD_TARGETS avx512 avx2 sse4 sse2)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|ARM64)$")
  set(CLOTHSIM_SIMD_TARGETS neon)
else()
  set(CLOTHSIM_SIMD_TARGETS scalar)
endif()
# the last target is the processor's baseline (the compiler's own flags)
list(GET CLOTHSIM_SIMD_TARGETS -1 CLOTHSIM_SIMD_BASELINE_TARGET)
set(CLOTHSIM_SIMD_BASELINE_TARGET ${CLOTHSIM_SIMD_BASELINE_TARGET} PARENT_SCOPE)

# The simulation library: no graphics, no window. Only scene_loader.cpp sees the JSON library.
add_library(clothsim_core
  src/cloth_model.cpp
  src/cloth_state.cpp
  src/sim_params.cpp
  src/spatial_hash.cpp
  src/simd_dispatch.cpp
  src/step_workspace.cpp
  src/stage_team.cpp
  src/spin_barrier.cpp
  src/wind.cpp
  src/cloth_metrics.cpp
  src/cloth_mesh.cpp
  src/obj_export.cpp
  src/obj_sequence.cpp
  src/point_cache.cpp
  src/simulation.cpp
  src/atomic_file.cpp
  src/scene_loader.cpp
  src/input_file.cpp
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
  src/xpbd/self_contacts.cpp
  src/self_collision_check.cpp
)
target_include_directories(clothsim_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The build's options and the header-only JSON library stay out of the
# installed package (cmake/package.cmake); a static library's users link OpenMP.
target_link_libraries(clothsim_core
  PUBLIC Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:clothsim_options> $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> OpenMP::OpenMP_CXX)
# position-independent, so the Python module (a shared object) and other shared libraries can link it
set_target_properties(clothsim_core PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME core)
add_library(clothsim::core ALIAS clothsim_core)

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

