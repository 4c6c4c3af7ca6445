#pragma once
// Reads the triangles of a Wavefront OBJ file (v and f lines; polygons are
// split into fans; texture and normal indices are ignored) for mesh colliders.
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "clothsim/vec3.h"

namespace clothsim {

struct TriangleMesh {
  std::vector<Vec3> vertices;                // m, as written in the file
  std::vector<std::array<int, 3>> triangles; // 0-based vertex indices
  std::vector<int> triangle_line;            // the OBJ line of each triangle's face, for messages
};

// Throws SceneError(file, "line N", what is wrong) for a non-numeric vertex,
// a bad face index (0, beyond the vertices read so far, or not a number), a
// face of fewer than 3 vertices, or a file with no triangles (empty included).
TriangleMesh parse_obj(std::string_view text, const std::string& source);
// The same from a file; a missing or unreadable file is a SceneError too.
TriangleMesh load_obj(const std::filesystem::path& path);

}  // namespace clothsim
