#pragma once
// A closed triangle mesh collider (from an OBJ file) with a BVH for its queries.
// Inside test: the sign of (p - c) against the angle-weighted pseudonormal at
// the closest surface point c (Baerentzen & Aanaes 2005, "Signed distance
// computation using the angle weighted pseudonormal"): exact for a closed,
// consistently oriented mesh, which the builder checks.
#include <array>
#include <string>
#include <vector>

#include "clothsim/bvh.h"
#include "clothsim/collision_response.h"
#include "clothsim/motion.h"
#include "clothsim/obj_loader.h"

namespace clothsim {

struct MeshTriangle {
  Vec3 a, b, c;                     // m, corners, counter-clockwise seen from outside
  Vec3 normal;                      // unit outward face normal
  std::array<Vec3, 3> edge_normal;  // pseudonormals of edges ab, bc, ca (sum of both faces' normals)
  std::array<int, 3> vertex;        // indices into MeshCollider::vertex_normal
};

struct MeshCollider {
  std::string source;                   // the OBJ file, for messages
  std::vector<MeshTriangle> triangles;  // primitive k of the BVH is triangles[k]
  std::vector<Vec3> vertex_normal;      // angle-weighted pseudonormals
  Bvh bvh;
  double friction = 0.0;                // 0 (none) .. 1 (sticks)
  Motion motion;                        // about the bounding box centre (motion.h)
};

// Places the mesh (vertex * scale + offset), welds vertices at the same
// position, checks that it is closed (every edge shared by exactly two faces
// in opposite directions) and encloses a volume, orients it outward and builds
// the BVH. Throws SceneError(source, "line N", ...) naming the face at fault.
MeshCollider build_mesh_collider(const TriangleMesh& mesh, const Vec3& offset, double scale, double friction,
                                 const std::string& source);

struct MeshPoint {
  Vec3 point;         // closest surface point
  Vec3 pseudonormal;  // there (not unit length)
  double distance2 = 0.0;
  int triangle = -1;
};
// The closest surface point to p (BVH search, no allocation).
MeshPoint mesh_closest_point(const MeshCollider& mesh, const Vec3& p);
// Whether p is inside or on the surface.
bool mesh_contains(const MeshCollider& mesh, const Vec3& p);

// A mass whose step last -> position entered the mesh through a face (the
// segment hits it from the outside; the first such face along the segment)
// goes back to that side like the plane: to its position projected onto the
// face's plane, SURFACE_OFFSET out along the face normal; otherwise a mass
// inside (or on) goes to the closest surface point, SURFACE_OFFSET outward.
// Both through the shared response with the mesh's friction, or a given one.
Vec3 collide_mesh(const MeshCollider& mesh, const Vec3& position, const Vec3& last_position,
                  Friction friction);
inline Vec3 collide_mesh(const MeshCollider& mesh, const Vec3& position, const Vec3& last_position) {
  return collide_mesh(mesh, position, last_position, {mesh.friction});
}

}  // namespace clothsim
