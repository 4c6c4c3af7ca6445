// The Python module `clothsim` (docs/python.md): converts between Python and
// the core library and forwards; the simulation itself is clothsim::Simulation.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include "clothsim/errors.h"
#include "clothsim/obj_export.h"
#include "clothsim/scene.h"
#include "clothsim/simulation.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace clothsim {
namespace {

// Raised as clothsim.UnstableError when a frame leaves the cloth unusable.
class UnstableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

Scene scene_from(const py::object& source) {
  if (py::isinstance<py::dict>(source)) {
    const std::string text = py::module_::import("json").attr("dumps")(source).cast<std::string>();
    return parse_scene(text, "<dict>");
  }
  py::object path;
  try {
    path = py::module_::import("os").attr("fspath")(source);
  } catch (const py::error_already_set&) {
    throw py::type_error("clothsim.load: expected a scene path (str or os.PathLike) or a dict, got " +
                         py::repr(source.get_type()).cast<std::string>());
  }
  if (!py::isinstance<py::str>(path))
    throw py::type_error("clothsim.load: a scene path must be text, not bytes");
  return load_scene(path.cast<std::string>());
}

const char* self_collision_name(SelfCollisionMode mode) {
  switch (mode) {
    case SelfCollisionMode::off:
      return "off";
    case SelfCollisionMode::point:
      return "point";
    case SelfCollisionMode::robust:
      return "robust";
  }
  return "?";
}

SelfCollisionMode parse_self_collision(const std::string& name) {
  for (SelfCollisionMode m : {SelfCollisionMode::off, SelfCollisionMode::point, SelfCollisionMode::robust})
    if (name == self_collision_name(m)) return m;
  throw ParamError("invalid simulation parameter: self_collision must be 'off', 'point' or 'robust', got '" +
                   name + "'");
}

py::array_t<double> positions_array(const ClothState& state) {
  const py::ssize_t n = state.particle_count();
  py::array_t<double> out({n, py::ssize_t{3}});
  auto a = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i)
    for (int axis = 0; axis < 3; ++axis) a(i, axis) = state.position[axis][static_cast<std::size_t>(i)];
  return out;
}

py::dict collider_dict(const Sphere& s) {
  return py::dict("kind"_a = "sphere", "origin"_a = s.origin, "radius"_a = s.radius,
                  "friction"_a = s.friction);
}
py::dict collider_dict(const Plane& s) {
  return py::dict("kind"_a = "plane", "point"_a = s.point, "normal"_a = s.normal, "friction"_a = s.friction);
}
py::dict collider_dict(const Box& s) {
  return py::dict("kind"_a = "box", "center"_a = s.center, "half_extents"_a = s.half_extents,
                  "rotation"_a = s.rotation, "friction"_a = s.friction);
}
py::dict collider_dict(const Capsule& s) {
  return py::dict("kind"_a = "capsule", "a"_a = s.a, "b"_a = s.b, "radius"_a = s.radius,
                  "friction"_a = s.friction);
}
py::dict collider_dict(const MeshCollider& s) {
  return py::dict("kind"_a = "mesh", "source"_a = s.source, "triangles"_a = s.triangles.size(),
                  "friction"_a = s.friction);
}

}  // namespace
}  // namespace clothsim

using namespace clothsim;

PYBIND11_MODULE(clothsim, m) {
  m.doc() = "clothsim: a mass-spring cloth simulator (docs/python.md)";

  // the base first: pybind11 tries the translators last registered first
  py::register_exception<Error>(m, "Error", PyExc_RuntimeError);
  py::register_exception<SceneError>(m, "SceneError", PyExc_ValueError);
  py::register_exception<ParamError>(m, "ParamError", PyExc_ValueError);
  py::register_exception<ExportError>(m, "ExportError", PyExc_OSError);
  py::register_exception<UnstableError>(m, "UnstableError", PyExc_RuntimeError);

  py::class_<Wind>(m, "Wind", "The air the cloth moves through (docs/wind.md).")
      .def(py::init<>())
      .def_readwrite("direction", &Wind::direction, "unit vector, where the air goes")
      .def_readwrite("speed", &Wind::speed, "m/s, of the mean flow (0: no wind stage)")
      .def_readwrite("turbulence", &Wind::turbulence, "0..1, gust amplitude as a fraction of speed")
      .def_readwrite("length_scale", &Wind::length_scale, "m, size of a gust")
      .def_readwrite("time_scale", &Wind::time_scale, "s, how long a gust keeps its shape")
      .def_readwrite("air_density", &Wind::air_density, "kg/m^3")
      .def_readwrite("drag_coefficient", &Wind::drag_coefficient)
      .def_readwrite("lift_coefficient", &Wind::lift_coefficient);

  py::class_<SimParams>(m, "Params", "The settings panel's parameters; assign to Simulation.params to apply.")
      .def(py::init<>())
      .def_readwrite("enable_structural", &SimParams::enable_structural)
      .def_readwrite("enable_shearing", &SimParams::enable_shearing)
      .def_readwrite("enable_bending", &SimParams::enable_bending)
      .def_readwrite("ks", &SimParams::ks, "N/m, spring constant of every spring")
      .def_readwrite("density", &SimParams::density, "kg/m^2")
      .def_readwrite("damping", &SimParams::damping, "percent of the velocity removed per step")
      .def_readwrite("frames_per_sec", &SimParams::frames_per_sec)
      .def_readwrite("simulation_steps", &SimParams::simulation_steps, "time steps per frame")
      .def_readwrite("gravity", &SimParams::gravity, "m/s^2")
      .def_property(
          "self_collision", [](const SimParams& p) { return self_collision_name(p.self_collision); },
          [](SimParams& p, const std::string& mode) { p.self_collision = parse_self_collision(mode); },
          "'off', 'point' or 'robust'")
      .def_readwrite("wind", &SimParams::wind)
      .def_readwrite("tear_stretch", &SimParams::tear_stretch, "x rest length; 0: never tears")
      .def_property_readonly("dt", &SimParams::dt, "s, one time step")
      .def("validate", &SimParams::validate, "Raises ParamError naming the first field out of range.")
      .def("__repr__", [](const SimParams& p) {
        char text[256];
        std::snprintf(
            text, sizeof text,
            "clothsim.Params(ks=%g, density=%g, damping=%g, frames_per_sec=%d, simulation_steps=%d, "
            "self_collision='%s', tear_stretch=%g)",
            p.ks, p.density, p.damping, p.frames_per_sec, p.simulation_steps,
            self_collision_name(p.self_collision), p.tear_stretch);
        return std::string(text);
      });

  py::class_<Simulation>(m, "Simulation", "A scene made ready to step (clothsim.load makes one).")
      .def(
          "run",
          [](Simulation& sim, long frames) {
            Instability u;
            {
              py::gil_scoped_release unlocked;
              u = sim.run(frames);
            }
            if (u.unstable)
              throw UnstableError("the simulation became unstable at step " + std::to_string(u.step) + ": " +
                                  u.reason + " (try a smaller ks or more simulation_steps)");
          },
          "frames"_a = 1,
          "Steps `frames` frames (params.simulation_steps steps each). Raises UnstableError, leaving the "
          "unstable state, when a frame makes the cloth unusable.")
      .def("reset", &Simulation::reset, "Back to the scene's initial state, pins and colliders; params stay.")
      .def_property_readonly(
          "time", [](const Simulation& s) { return s.state().time; }, "simulated seconds")
      .def_property_readonly("frames", &Simulation::frames, "frames simulated since load or reset")
      .def_property_readonly("step_count", [](const Simulation& s) { return s.state().step_count; })
      .def_property_readonly("particle_count", [](const Simulation& s) { return s.model().particle_count; })
      .def_property_readonly(
          "grid_shape",
          [](const Simulation& s) {
            return py::make_tuple(s.model().num_height_points, s.model().num_width_points);
          },
          "(rows, columns): positions.reshape(*grid_shape, 3) is the grid")
      .def_property_readonly(
          "positions", [](const Simulation& s) { return positions_array(s.state()); },
          "m, float64 (N, 3), mass index row-major (the OBJ's vertex order); a copy")
      .def_property_readonly(
          "pinned",
          [](const Simulation& s) {
            py::array_t<bool> out(s.model().particle_count);
            auto a = out.mutable_unchecked<1>();
            for (int i = 0; i < s.model().particle_count; ++i) a(i) = s.model().pinned[i] != 0;
            return out;
          },
          "bool (N,), a copy")
      .def_property_readonly(
          "triangles",
          [](const Simulation& s) {
            const auto& t = s.model().triangles;
            py::array_t<std::int32_t> out({static_cast<py::ssize_t>(t.size()), py::ssize_t{3}});
            auto a = out.mutable_unchecked<2>();
            for (std::size_t k = 0; k < t.size(); ++k)
              for (int c = 0; c < 3; ++c) a(static_cast<py::ssize_t>(k), c) = t[k][c];
            return out;
          },
          "int32 (M, 3), mass indices of every triangle of the grid (torn ones included); a copy")
      .def_property_readonly("torn_springs", [](const Simulation& s) { return s.state().torn_springs; })
      .def_property_readonly(
          "state_hash", [](const Simulation& s) { return state_hash(s.state()); },
          "FNV-1a over the positions' bytes: equal states hash equal")
      .def_property_readonly("threads", &Simulation::threads, "as given to load (0: the stepper's choice)")
      .def_property(
          "params", [](const Simulation& s) { return s.params(); }, &Simulation::set_params,
          "a copy of the parameters; assigning validates (ParamError) and applies them")
      .def(
          "index", [](const Simulation& s, int x, int y) { return s.model().index(x, y); }, "x"_a, "y"_a,
          "mass index of grid point (x, y)")
      .def(
          "pin", [](Simulation& s, int i) { s.set_pinned(i, true); }, "i"_a, "Pins mass i where it is now.")
      .def(
          "unpin", [](Simulation& s, int i) { s.set_pinned(i, false); }, "i"_a, "Frees mass i.")
      .def_property_readonly(
          "colliders",
          [](const Simulation& s) {
            py::list out;
            for_each_collider(s.colliders(), [&](const auto& shape) { out.append(collider_dict(shape)); });
            return out;
          },
          "the colliders where they are now, as dicts, in the order spheres, planes, boxes, capsules, meshes")
      .def(
          "move_collider",
          [](Simulation& s, const std::string& kind, int index, const Vec3& translation,
             const Eigen::Matrix3d& rotation) {
            s.move_collider(parse_collider_kind(kind), index, RigidPose{rotation, translation});
          },
          "kind"_a, "index"_a, "translation"_a = Vec3(0, 0, 0), "rotation"_a = Eigen::Matrix3d::Identity(),
          "Moves collider `index` of `kind` ('sphere', 'plane', 'box', 'capsule'): rotation about its "
          "centre, "
          "then translation (m). A jump between frames.")
      .def(
          "export_obj",
          [](const Simulation& s, const py::object& path) {
            write_obj(py::module_::import("os").attr("fspath")(path).cast<std::string>(), s.model(),
                      s.state());
          },
          "path"_a, "Writes the cloth as an OBJ file (atomically; ExportError on failure).");

  m.def(
      "load",
      [](const py::object& source, int threads, std::optional<std::uint64_t> seed) {
        Scene scene = scene_from(source);
        if (seed) scene.cloth.seed = *seed;
        return Simulation(std::move(scene), threads);
      },
      "source"_a, "threads"_a = 0, "seed"_a = py::none(),
      "A Simulation of a scene: a path (str or os.PathLike) or a dict of the scene JSON's content. "
      "threads as the headless runner's --threads (0: one below 20,000 masses), seed as its --seed. "
      "Raises SceneError (a ValueError) naming the file or '<dict>', the JSON path and what was expected.");
}
