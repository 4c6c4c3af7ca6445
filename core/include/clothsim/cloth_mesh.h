#pragma once
// Surface normals of the cloth mesh, shared by the viewer and the OBJ export.
#include <vector>

#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"

namespace clothsim {

// Per-vertex normals: the area-weighted average of the normals of the intact
// triangles around each mass (torn ones are not drawn: tearing.h), normalised
// (a zero sum gives (0, 1, 0)).
// `normals` is resized to the particle count; reuse it to avoid allocating.
void compute_vertex_normals(const ClothModel& model, const ClothState& state,
                            std::vector<Vec3>& normals);

}  // namespace clothsim
