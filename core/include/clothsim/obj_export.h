#pragma once
// Wavefront OBJ export of the cloth mesh: vertex i is mass i (row-major grid
// order), with normals, uvs and two triangles per grid cell, less the torn ones.
#include <filesystem>
#include <string>

#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"

namespace clothsim {

// The OBJ text of the current state.
std::string cloth_to_obj(const ClothModel& model, const ClothState& state);

// Writes it to `path` through a temporary file renamed when complete.
// Throws ExportError (with the path and the system's reason) on failure.
void write_obj(const std::filesystem::path& path, const ClothModel& model, const ClothState& state);

// "DIR/frame_000042.obj"
std::filesystem::path obj_frame_path(const std::filesystem::path& dir, long frame);

}  // namespace clothsim
