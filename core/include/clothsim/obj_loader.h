#pragma once
// Reads the triangles of a Wavefront OBJ file (v and f lines; polygons are
// split into fans; texture and normal indices are ignored) for mesh colliders.
#include <array>
#include <cstdint>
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
// The largest OBJ file load_obj reads: 256 MiB holds a few million triangles
// (40 to 80 bytes of text each), far more than a collider tested every step
// can afford, and a file that size still fits in memory with its mesh.
inline constexpr std::uintmax_t max_obj_file_bytes = std::uintmax_t{256} << 20;

// The same from a file. A SceneError too, at once, for a path that is missing,
// unreadable, a directory, not a regular file (a device such as /dev/zero, a
// FIFO, a socket) or larger than max_obj_file_bytes.
TriangleMesh load_obj(const std::filesystem::path& path);

}  // namespace clothsim
