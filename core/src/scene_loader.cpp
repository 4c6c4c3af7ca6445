// The only file that includes the JSON library: it reads a scene file into a
// Scene, checking every value and naming the file and JSON path of the first
// one that is wrong.
#include <cmath>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "clothsim/errors.h"
#include "clothsim/scene.h"
#include "input_file.h"

namespace clothsim {

SceneError::SceneError(std::string file, std::string json_path, std::string message)
    : Error(file + ": " + (json_path.empty() ? "" : json_path + ": ") + message),
      file_(std::move(file)),
      json_path_(std::move(json_path)),
      message_(std::move(message)) {}

double estimated_memory_bytes(double particles) {
  // Measured on the heap for 10 x 10 to 400 x 400 (scene_loader_test holds
  // it): model 278-296 (rest positions, uv, flags, six spring families and
  // the flat spring list, triangles) + state 72-74 (positions, spring masks)
  // + workspace 446-480 (family forces, wind, pushes, the point hash and the
  // robust mode's hash) = 811-832 bytes per mass, rounded up.
  constexpr double bytes_per_particle = 880.0;
  return particles * bytes_per_particle;
}

namespace {

using nlohmann::json;

// The start of v's JSON text, stopping soon after `limit` characters: dump()
// would recurse through the whole value (a stack overflow on deep nesting).
void preview(const json& v, std::string& out, std::size_t limit) {
  if (!v.is_array() && !v.is_object()) {
    out += v.dump();
    return;
  }
  const bool object = v.is_object();
  out += object ? '{' : '[';
  bool first = true;
  for (auto it = v.begin(); it != v.end() && out.size() <= limit; ++it) {
    if (!first) out += ',';
    first = false;
    if (object) out += json(it.key()).dump() + ':';
    preview(it.value(), out, limit);
  }
  out += object ? '}' : ']';
}

std::string describe(const json& v) {
  std::string text;
  preview(v, text, 40);
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return std::string(v.type_name()) + " " + text;
}

// A key as it can stand in a one-line message: quoted and escaped when it
// holds control characters, quotes or backslashes, and cut when long.
std::string printable_key(const std::string& key) {
  bool plain = key.size() <= 40;
  for (unsigned char ch : key) plain = plain && ch >= 0x20 && ch != 0x7f && ch != '"' && ch != '\\';
  if (plain) return key;
  std::string text = json(key).dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

std::string join_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// Reads values out of one file's JSON, failing with file + path + reason.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw SceneError(file_, path, message);
  }

  void require_object(const json& v, const std::string& path) const {
    if (!v.is_object()) fail(path, "expected an object, got " + describe(v));
  }

  void reject_unknown_keys(const json& obj, const std::string& path,
                           std::initializer_list<const char*> allowed) const {
    for (const auto& [key, value] : obj.items()) {
      bool known = false;
      for (const char* a : allowed) known = known || key == a;
      if (known) continue;
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(join_path(path, printable_key(key)), "unknown key (expected one of: " + list + ")");
    }
  }

  const json& required(const json& obj, const std::string& path, const char* key) const {
    if (!obj.contains(key)) fail(join_path(path, key), "missing required key");
    return obj.at(key);
  }

  double number(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "expected a number, got " + describe(v));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(path, "expected a finite number, got " + v.dump());
    return d;
  }

  double number_in(const json& v, const std::string& path, double lo, double hi, const char* range) const {
    const double d = number(v, path);
    if (!(d >= lo && d <= hi)) fail(path, std::string("expected a number ") + range + ", got " + v.dump());
    return d;
  }

  double positive(const json& v, const std::string& path) const {
    const double d = number(v, path);
    if (!(d > 0)) fail(path, "expected a number > 0, got " + v.dump());
    return d;
  }

  long long integer(const json& v, const std::string& path, long long lo, long long hi) const {
    const double d = number(v, path);
    if (d != std::floor(d)) fail(path, "expected a whole number, got " + v.dump());
    if (d < static_cast<double>(lo) || d > static_cast<double>(hi))
      fail(path, "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                     ", got " + v.dump());
    return static_cast<long long>(d);
  }

  bool boolean(const json& v, const std::string& path) const {
    if (!v.is_boolean()) fail(path, "expected true or false, got " + describe(v));
    return v.get<bool>();
  }

  Vec3 vec3(const json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 3) fail(path, "expected an array of 3 numbers, got " + describe(v));
    Vec3 out;
    for (int k = 0; k < 3; ++k) out[k] = number(v[k], path + "[" + std::to_string(k) + "]");
    return out;
  }

  double friction(const json& obj, const std::string& path) const {
    if (!obj.contains("friction")) return 0.0;
    return number_in(obj["friction"], join_path(path, "friction"), 0.0, 1.0, "in [0, 1]");
  }

 private:
  std::string file_;
};

// A non-zero vector, normalised.
Vec3 unit_vector(const Reader& r, const json& v, const std::string& path) {
  const Vec3 d = r.vec3(v, path);
  if (!(d.norm() > 1e-12)) r.fail(path, "expected a non-zero vector, got " + v.dump());
  return d.normalized();
}

constexpr double pi = 3.14159265358979323846;

// "motion": {"velocity": [..], "oscillation": {"amplitude": [..], "period": s, "phase_deg": d},
//            "circle": {"radius": m, "period": s, "axis": [..]}, "spin": {"axis": [..], "degrees_per_second": d}}
// every part optional (docs/motion.md).
Motion read_motion(const Reader& r, const json& m, const std::string& path) {
  r.require_object(m, path);
  r.reject_unknown_keys(m, path, {"velocity", "oscillation", "circle", "spin"});
  Motion motion;
  if (m.contains("velocity")) motion.velocity = r.vec3(m["velocity"], path + ".velocity");
  if (m.contains("oscillation")) {
    const std::string p = path + ".oscillation";
    const json& o = m["oscillation"];
    r.require_object(o, p);
    r.reject_unknown_keys(o, p, {"amplitude", "period", "phase_deg"});
    motion.oscillation_amplitude = r.vec3(r.required(o, p, "amplitude"), p + ".amplitude");
    motion.oscillation_period = r.positive(r.required(o, p, "period"), p + ".period");
    if (o.contains("phase_deg")) motion.oscillation_phase = r.number(o["phase_deg"], p + ".phase_deg") * pi / 180.0;
  }
  if (m.contains("circle")) {
    const std::string p = path + ".circle";
    const json& c = m["circle"];
    r.require_object(c, p);
    r.reject_unknown_keys(c, p, {"radius", "period", "axis"});
    motion.circle_radius = r.positive(r.required(c, p, "radius"), p + ".radius");
    motion.circle_period = r.positive(r.required(c, p, "period"), p + ".period");
    if (c.contains("axis")) motion.circle_axis = unit_vector(r, c["axis"], p + ".axis");
  }
  if (m.contains("spin")) {
    const std::string p = path + ".spin";
    const json& sp = m["spin"];
    r.require_object(sp, p);
    r.reject_unknown_keys(sp, p, {"axis", "degrees_per_second"});
    motion.spin_axis = unit_vector(r, r.required(sp, p, "axis"), p + ".axis");
    motion.spin_rate = r.number_in(r.required(sp, p, "degrees_per_second"), p + ".degrees_per_second", -1e6, 1e6,
                                   "in [-1e6, 1e6]") * pi / 180.0;
  }
  return motion;
}

Motion optional_motion(const Reader& r, const json& obj, const std::string& path) {
  return obj.contains("motion") ? read_motion(r, obj["motion"], path + ".motion") : Motion{};
}

constexpr long long max_points_per_side = 100000;

void read_cloth(const Reader& r, const json& c, Scene& scene) {
  const std::string path = "cloth";
  r.require_object(c, path);
  r.reject_unknown_keys(c, path,
                        {"width", "height", "num_width_points", "num_height_points", "thickness",
                         "orientation", "pinned", "damping", "density", "ks", "enable_structural",
                         "enable_shearing", "enable_bending", "tear_stretch"});
  ClothSpec& cloth = scene.cloth;
  SimParams& params = scene.params;
  cloth.width = r.positive(r.required(c, path, "width"), "cloth.width");
  cloth.height = r.positive(r.required(c, path, "height"), "cloth.height");
  cloth.num_width_points = static_cast<int>(
      r.integer(r.required(c, path, "num_width_points"), "cloth.num_width_points", 1, max_points_per_side));
  cloth.num_height_points = static_cast<int>(
      r.integer(r.required(c, path, "num_height_points"), "cloth.num_height_points", 1, max_points_per_side));
  const double particles = double(cloth.num_width_points) * cloth.num_height_points;
  const double bytes = estimated_memory_bytes(particles);
  if (bytes > max_scene_memory_bytes) {
    std::ostringstream msg;
    msg << "a " << cloth.num_width_points << " x " << cloth.num_height_points << " grid needs about "
        << std::fixed;
    msg.precision(1);
    msg << bytes / (1024.0 * 1024 * 1024) << " GiB, more than the limit of "
        << max_scene_memory_bytes / (1024.0 * 1024 * 1024) << " GiB";
    r.fail("cloth.num_width_points", msg.str());
  }
  if (c.contains("thickness"))
    cloth.thickness = r.number_in(c["thickness"], "cloth.thickness", 0.0, std::numeric_limits<double>::max(), ">= 0");
  if (c.contains("orientation")) {
    const json& o = c["orientation"];
    if (o == "horizontal" || o == 0) cloth.orientation = Orientation::horizontal;
    else if (o == "vertical" || o == 1) cloth.orientation = Orientation::vertical;
    else r.fail("cloth.orientation", "expected 0 (horizontal) or 1 (vertical), got " + describe(o));
  }
  if (c.contains("pinned")) {
    const json& pins = c["pinned"];
    if (!pins.is_array()) r.fail("cloth.pinned", "expected an array of [x, y] grid indices, got " + describe(pins));
    for (std::size_t k = 0; k < pins.size(); ++k) {
      const std::string pin_path = "cloth.pinned[" + std::to_string(k) + "]";
      const json& pin = pins[k];
      if (!pin.is_array() || pin.size() != 2) r.fail(pin_path, "expected [x, y], got " + describe(pin));
      const int x = static_cast<int>(r.integer(pin[0], pin_path + "[0]", 0, cloth.num_width_points - 1));
      const int y = static_cast<int>(r.integer(pin[1], pin_path + "[1]", 0, cloth.num_height_points - 1));
      cloth.pinned.push_back({x, y});
    }
  }
  if (c.contains("damping")) params.damping = r.number_in(c["damping"], "cloth.damping", 0.0, 100.0, "in [0, 100] (percent)");
  if (c.contains("density")) params.density = r.positive(c["density"], "cloth.density");
  if (c.contains("ks")) params.ks = r.number_in(c["ks"], "cloth.ks", 0.0, 1e12, "in [0, 1e12] (N/m)");
  if (c.contains("enable_structural")) params.enable_structural = r.boolean(c["enable_structural"], "cloth.enable_structural");
  if (c.contains("enable_shearing")) params.enable_shearing = r.boolean(c["enable_shearing"], "cloth.enable_shearing");
  if (c.contains("enable_bending")) params.enable_bending = r.boolean(c["enable_bending"], "cloth.enable_bending");
  if (c.contains("tear_stretch")) {
    // 0 is "never tears"; at or below 1 a spring would tear at rest
    const double t = r.number(c["tear_stretch"], "cloth.tear_stretch");
    if (!(t == 0.0 || t > 1.0))
      r.fail("cloth.tear_stretch", "expected 0 (no tearing) or a number > 1 (x rest length), got " +
                                       c["tear_stretch"].dump());
    params.tear_stretch = t;
  }
}

// A collider key holds one object or an array of them; calls read(obj, path) for each.
template <class ReadOne>
void for_each_object(const Reader& r, const json& v, const std::string& key, ReadOne&& read) {
  if (v.is_object()) {
    read(v, key);
    return;
  }
  if (!v.is_array()) r.fail(key, "expected an object or an array of objects, got " + describe(v));
  for (std::size_t k = 0; k < v.size(); ++k) {
    const std::string path = key + "[" + std::to_string(k) + "]";
    r.require_object(v[k], path);
    read(v[k], path);
  }
}

Sphere read_sphere(const Reader& r, const json& s, const std::string& path) {
  r.reject_unknown_keys(s, path, {"origin", "radius", "friction", "motion"});
  Sphere sphere;
  sphere.origin = r.vec3(r.required(s, path, "origin"), path + ".origin");
  sphere.radius = r.positive(r.required(s, path, "radius"), path + ".radius");
  sphere.friction = r.friction(s, path);
  sphere.motion = optional_motion(r, s, path);
  return sphere;
}

Plane read_plane(const Reader& r, const json& p, const std::string& path) {
  r.reject_unknown_keys(p, path, {"point", "normal", "friction", "motion"});
  Plane plane;
  plane.point = r.vec3(r.required(p, path, "point"), path + ".point");
  const Vec3 normal = r.vec3(r.required(p, path, "normal"), path + ".normal");
  if (!(normal.norm() > 1e-12)) r.fail(path + ".normal", "expected a non-zero vector, got [0, 0, 0]");
  plane.normal = normal.normalized();
  plane.friction = r.friction(p, path);
  plane.motion = optional_motion(r, p, path);
  return plane;
}

Box read_box(const Reader& r, const json& b, const std::string& path) {
  r.reject_unknown_keys(b, path, {"center", "half_extents", "rotation_deg", "friction", "motion"});
  Box box;
  box.center = r.vec3(r.required(b, path, "center"), path + ".center");
  const std::string half_path = path + ".half_extents";
  const json& half = r.required(b, path, "half_extents");
  box.half_extents = r.vec3(half, half_path);
  for (int k = 0; k < 3; ++k) r.positive(half[k], half_path + "[" + std::to_string(k) + "]");
  if (b.contains("rotation_deg"))
    box.rotation = rotation_from_degrees(r.vec3(b["rotation_deg"], path + ".rotation_deg"));
  box.friction = r.friction(b, path);
  box.motion = optional_motion(r, b, path);
  return box;
}

Capsule read_capsule(const Reader& r, const json& c, const std::string& path) {
  r.reject_unknown_keys(c, path, {"a", "b", "radius", "friction", "motion"});
  Capsule capsule;
  capsule.a = r.vec3(r.required(c, path, "a"), path + ".a");
  capsule.b = r.vec3(r.required(c, path, "b"), path + ".b");  // a == b is a sphere
  capsule.radius = r.positive(r.required(c, path, "radius"), path + ".radius");
  capsule.friction = r.friction(c, path);
  capsule.motion = optional_motion(r, c, path);
  return capsule;
}

// "obj" is relative to the scene file's directory; OBJ errors name the OBJ
// file and line, after the scene file and JSON path.
MeshCollider read_mesh(const Reader& r, const json& m, const std::string& path,
                       const std::filesystem::path& scene_dir) {
  r.reject_unknown_keys(m, path, {"obj", "offset", "scale", "friction", "motion"});
  const json& obj = r.required(m, path, "obj");
  if (!obj.is_string() || obj.get<std::string>().empty())
    r.fail(path + ".obj", "expected the path of an OBJ file, got " + describe(obj));
  const Vec3 offset = m.contains("offset") ? r.vec3(m["offset"], path + ".offset") : Vec3::Zero();
  const double scale = m.contains("scale") ? r.positive(m["scale"], path + ".scale") : 1.0;
  const double friction = r.friction(m, path);
  const Motion motion = optional_motion(r, m, path);
  const std::filesystem::path file = scene_dir / obj.get<std::string>();
  MeshCollider mesh;
  try {
    mesh = build_mesh_collider(load_obj(file), offset, scale, friction, file.string());
  } catch (const SceneError& e) {
    r.fail(path + ".obj", e.what());
  }
  mesh.motion = motion;
  return mesh;
}

// "wind": {"direction": [x, y, z], "speed": m/s, "turbulence": 0..1, ...};
// every key optional, defaults in Wind (sim_params.h).
Wind read_wind(const Reader& r, const json& w) {
  const std::string path = "wind";
  r.require_object(w, path);
  r.reject_unknown_keys(w, path,
                        {"direction", "speed", "turbulence", "length_scale", "time_scale", "air_density",
                         "drag_coefficient", "lift_coefficient"});
  Wind wind;
  if (w.contains("direction")) {
    const Vec3 d = r.vec3(w["direction"], "wind.direction");
    if (!(d.norm() > 1e-12)) r.fail("wind.direction", "expected a non-zero vector, got " + w["direction"].dump());
    wind.direction = d.normalized();
  }
  if (w.contains("speed")) wind.speed = r.number_in(w["speed"], "wind.speed", 0.0, 1000.0, "in [0, 1000] (m/s)");
  if (w.contains("turbulence"))
    wind.turbulence = r.number_in(w["turbulence"], "wind.turbulence", 0.0, 1.0, "in [0, 1] (fraction of speed)");
  if (w.contains("length_scale")) wind.length_scale = r.positive(w["length_scale"], "wind.length_scale");
  if (w.contains("time_scale")) wind.time_scale = r.positive(w["time_scale"], "wind.time_scale");
  if (w.contains("air_density"))
    wind.air_density = r.number_in(w["air_density"], "wind.air_density", 0.0, 1e4, "in [0, 1e4] (kg/m^3)");
  if (w.contains("drag_coefficient"))
    wind.drag_coefficient = r.number_in(w["drag_coefficient"], "wind.drag_coefficient", 0.0, 10.0, "in [0, 10]");
  if (w.contains("lift_coefficient"))
    wind.lift_coefficient = r.number_in(w["lift_coefficient"], "wind.lift_coefficient", 0.0, 10.0, "in [0, 10]");
  return wind;
}

// "shading": {"mode": "textured", "shadows": true, ...}: how the viewer draws the
// scene (docs/shading.md). "texture" is relative to the scene file's directory
// and must exist; the viewer decodes it.
ShadingSpec read_shading(const Reader& r, const json& v, const std::filesystem::path& scene_dir) {
  const std::string path = "shading";
  r.require_object(v, path);
  r.reject_unknown_keys(v, path, {"mode", "shadows", "texture_repeat", "bump_strength", "displacement", "texture"});
  ShadingSpec spec;
  if (v.contains("mode")) {
    const json& m = v["mode"];
    const auto mode = m.is_string() ? shading_mode_from_name(m.get<std::string>()) : std::nullopt;
    if (!mode)
      r.fail("shading.mode",
             "expected \"wireframe\", \"normals\", \"shaded\", \"textured\", \"bump\", \"displacement\" or "
             "\"mirror\", got " + describe(m));
    spec.mode = *mode;
  }
  if (v.contains("shadows")) spec.shadows = r.boolean(v["shadows"], "shading.shadows");
  if (v.contains("texture_repeat"))
    spec.texture_repeat = r.number_in(v["texture_repeat"], "shading.texture_repeat", 0.01, 1000.0, "in [0.01, 1000]");
  if (v.contains("bump_strength"))
    spec.bump_strength = r.number_in(v["bump_strength"], "shading.bump_strength", 0.0, 10.0, "in [0, 10]");
  if (v.contains("displacement"))
    spec.displacement = r.number_in(v["displacement"], "shading.displacement", 0.0, 1.0, "in [0, 1] (m)");
  if (v.contains("texture")) {
    const json& t = v["texture"];
    if (!t.is_string() || t.get<std::string>().empty())
      r.fail("shading.texture", "expected the path of a PNG file, got " + describe(t));
    spec.texture = scene_dir / t.get<std::string>();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(spec.texture, ec))
      r.fail("shading.texture", "cannot find the texture file " + spec.texture.string());
  }
  return spec;
}

void read_simulation_keys(const Reader& r, const json& root, Scene& scene) {
  SimParams& params = scene.params;
  if (root.contains("wind")) params.wind = read_wind(r, root["wind"]);
  if (root.contains("frames_per_sec"))
    params.frames_per_sec = static_cast<int>(r.integer(root["frames_per_sec"], "frames_per_sec", 1, 100000));
  if (root.contains("simulation_steps")) {
    params.simulation_steps = static_cast<int>(r.integer(root["simulation_steps"], "simulation_steps", 1, 100000));
    params.damping_steps = params.simulation_steps;
    scene.sets_simulation_steps = true;
  }
  if (root.contains("solver")) {
    const json& v = root["solver"];
    const std::optional<Solver> solver = v.is_string() ? solver_from_name(v.get<std::string>()) : std::nullopt;
    if (!solver) r.fail("solver", "expected \"verlet\" or \"xpbd\", got " + describe(v));
    use_solver(scene, *solver);
  }
  if (root.contains("self_friction"))
    params.self_friction = r.number_in(root["self_friction"], "self_friction", 0.0, 1.0, "in [0, 1]");
  if (root.contains("gravity")) params.gravity = r.vec3(root["gravity"], "gravity");
  if (root.contains("seed")) {
    const json& s = root["seed"];
    if (!s.is_number_unsigned()) r.fail("seed", "expected a whole number >= 0, got " + describe(s));
    scene.cloth.seed = s.get<std::uint64_t>();
  }
  if (root.contains("self_collision")) {
    const json& sc = root["self_collision"];
    if (sc == true || sc == "point") params.self_collision = SelfCollisionMode::point;
    else if (sc == false || sc == "off") params.self_collision = SelfCollisionMode::off;
    else if (sc == "robust") params.self_collision = SelfCollisionMode::robust;
    else r.fail("self_collision", "expected true, false, \"off\", \"point\" or \"robust\", got " + describe(sc));
  }
}

}  // namespace

Scene parse_scene(std::string_view json_text, const std::string& source) {
  const Reader r(source);
  json root;
  try {
    root = json::parse(json_text.begin(), json_text.end());
  } catch (const json::exception& e) {  // parse errors, and numbers too large for a double
    std::string what = e.what();
    const auto tag_end = what.find("] ");
    r.fail("", "malformed JSON: " + (tag_end == std::string::npos ? what : what.substr(tag_end + 2)));
  }
  if (!root.is_object()) r.fail("", "expected a JSON object at the top level, got " + describe(root));
  r.reject_unknown_keys(root, "",
                        {"cloth", "sphere", "plane", "box", "capsule", "mesh", "frames_per_sec",
                         "simulation_steps", "gravity", "seed", "self_collision", "self_friction", "solver", "wind",
                         "shading", "description"});
  Scene scene;
  scene.source = source;
  read_cloth(r, r.required(root, "", "cloth"), scene);
  if (root.contains("sphere"))
    for_each_object(r, root["sphere"], "sphere", [&](const json& o, const std::string& p) {
      scene.colliders.spheres.push_back(read_sphere(r, o, p));
    });
  if (root.contains("plane"))
    for_each_object(r, root["plane"], "plane", [&](const json& o, const std::string& p) {
      scene.colliders.planes.push_back(read_plane(r, o, p));
    });
  if (root.contains("box"))
    for_each_object(r, root["box"], "box", [&](const json& o, const std::string& p) {
      scene.colliders.boxes.push_back(read_box(r, o, p));
    });
  if (root.contains("capsule"))
    for_each_object(r, root["capsule"], "capsule", [&](const json& o, const std::string& p) {
      scene.colliders.capsules.push_back(read_capsule(r, o, p));
    });
  if (root.contains("mesh"))
    for_each_object(r, root["mesh"], "mesh", [&](const json& o, const std::string& p) {
      scene.colliders.meshes.push_back(read_mesh(r, o, p, std::filesystem::path(source).parent_path()));
    });
  read_simulation_keys(r, root, scene);
  if (root.contains("shading"))
    scene.shading = read_shading(r, root["shading"], std::filesystem::path(source).parent_path());
  if (root.contains("description") && !root["description"].is_string())
    r.fail("description", "expected a string, got " + describe(root["description"]));
  return scene;
}

void use_solver(Scene& scene, Solver solver) {
  scene.params.solver = solver;
  if (!scene.sets_simulation_steps)
    scene.params.simulation_steps = default_simulation_steps(solver, scene.cloth, scene.params.frames_per_sec);
}

Scene load_scene(const std::filesystem::path& path) {
  return parse_scene(read_input_file(path, max_scene_file_bytes, {"a scene file", "the file"}),
                     path.string());
}

}  // namespace clothsim
