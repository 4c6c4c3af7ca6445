#pragma once
// The shadow map's view: an orthographic box seen from the light, around the
// scene's bounding sphere. Pure maths, no GL, so it is tested without a window.
#include "clothsim_viewer/camera.h"

namespace clothsim {

// Maps world space to the light's clip space: the sphere (centre, radius) fits
// inside x, y, z in [-1, 1], looking from `light_position` towards `centre`.
Mat4 light_view_projection(const Vec3& light_position, const Vec3& centre, double radius);

// Clip space [-1, 1] to texture space [0, 1] (what the shader samples the shadow map with).
Mat4 clip_to_texture();

}  // namespace clothsim
