# The simulation library: no graphics, no window. Only scene_loader.cpp sees the JSON library.
add_library(clothsim_core
  src/cloth_model.cpp
  src/cloth_state.cpp
  src/sim_params.cpp
  src/spatial_hash.cpp
  src/step.cpp
  src/step_workspace.cpp
  src/verlet_kernels.cpp
  src/stage_team.cpp
  src/provot.cpp
  src/fused_forces.cpp
  src/point_self_collision.cpp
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
  src/xpbd/xpbd_step.cpp
  src/xpbd/distance_constraints.cpp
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
