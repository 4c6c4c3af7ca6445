#pragma once
// The benchmark's scenes: the seed scenes, and selfCollision scaled to N x N.
#include <string>

#include "clothsim/scene.h"

namespace clothsim::bench {

Scene seed_scene(const std::string& name);  // "sphere" -> scene/sphere.json
// selfCollision with an N x N cloth of 1 m, thickness 0.0095 * 50 / N so the
// ratio of thickness to spacing (and the work per mass) stays the seed's.
Scene scaled_self_collision(int n);
// The scene with ks lowered where needed so its fastest mode uses at most
// `load` of the explicit step's limit (docs/stability.md): the seed's material
// is past the limit from about 300 x 300.
Scene within_stability_limit(Scene s, double load);

}  // namespace clothsim::bench
