#pragma once
// The benchmark's scenes: the seed scenes, and selfCollision scaled to N x N.
#include <string>

#include "clothsim/scene.h"

namespace clothsim::bench {

Scene seed_scene(const std::string& name);  // "sphere" -> scene/sphere.json
// selfCollision with an N x N cloth of 1 m, thickness 0.0095 * 50 / N so the
// ratio of thickness to spacing (and the work per mass) stays the seed's.
Scene scaled_self_collision(int n);

}  // namespace clothsim::bench
