// A small Wavefront OBJ reader: positions ("v x y z [w]") and faces
// ("f i j k ...", each index "v", "v/vt", "v/vt/vn" or "v//vn", negative
// meaning relative to the end); every other statement is skipped.
#include "clothsim/obj_loader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

#include "clothsim/errors.h"
#include "input_file.h"

namespace clothsim {
namespace {

// Splits a line into whitespace-separated words (views into the line).
std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t k = 0;
  while (k < line.size()) {
    while (k < line.size() && (line[k] == ' ' || line[k] == '\t' || line[k] == '\r')) ++k;
    const std::size_t start = k;
    while (k < line.size() && line[k] != ' ' && line[k] != '\t' && line[k] != '\r') ++k;
    if (k > start) out.push_back(line.substr(start, k - start));
  }
  return out;
}

std::string quoted(std::string_view w) {
  std::string s(w.substr(0, 40));
  for (char& ch : s)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) ch = '?';
  return "\"" + s + (w.size() > 40 ? "...\"" : "\"");
}

}  // namespace

TriangleMesh parse_obj(std::string_view text, const std::string& source) {
  TriangleMesh mesh;
  int line_number = 0;
  auto fail = [&](const std::string& message) -> void {
    throw SceneError(source, "line " + std::to_string(line_number), message);
  };
  std::vector<int> face;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_number;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const std::vector<std::string_view> w = words(line);
    if (w.empty()) continue;
    if (w[0] == "v") {
      if (w.size() < 4 || w.size() > 5) fail("expected \"v x y z\", got " + std::to_string(w.size() - 1) + " values");
      Vec3 v;
      for (int k = 0; k < 3; ++k) {
        const std::string word(w[k + 1]);
        std::size_t used = 0;
        double d = 0;
        try {
          d = std::stod(word, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != word.size() || !std::isfinite(d)) fail("expected a number for the vertex, got " + quoted(w[k + 1]));
        v[k] = d;
      }
      mesh.vertices.push_back(v);
    } else if (w[0] == "f") {
      if (w.size() < 4) fail("a face needs at least 3 vertices, got " + std::to_string(w.size() - 1));
      face.clear();
      const long long count = static_cast<long long>(mesh.vertices.size());
      for (std::size_t k = 1; k < w.size(); ++k) {
        const std::string_view index_text = w[k].substr(0, w[k].find('/'));
        long long index = 0;
        const auto [end, ec] = std::from_chars(index_text.data(), index_text.data() + index_text.size(), index);
        if (ec != std::errc() || end != index_text.data() + index_text.size() || index_text.empty())
          fail("expected a vertex index, got " + quoted(w[k]));
        const long long resolved = index < 0 ? count + index : index - 1;  // OBJ counts from 1
        if (index == 0 || resolved < 0 || resolved >= count)
          fail("bad face index " + std::string(index_text) + " (" + std::to_string(count) +
               " vertices defined so far)");
        face.push_back(static_cast<int>(resolved));
      }
      for (std::size_t k = 1; k + 1 < face.size(); ++k) {  // fan
        mesh.triangles.push_back({face[0], face[k], face[k + 1]});
        mesh.triangle_line.push_back(line_number);
      }
    }
    // vt, vn, o, g, s, usemtl, mtllib, l, ...: not needed for collisions
  }
  if (mesh.triangles.empty()) {
    line_number = std::max(line_number, 1);
    throw SceneError(source, "", mesh.vertices.empty() && line_number <= 1 && text.find_first_not_of(" \t\r\n") == std::string_view::npos
                                     ? "the OBJ file is empty"
                                     : "the OBJ file has no triangles (no \"f\" lines)");
  }
  return mesh;
}

TriangleMesh load_obj(const std::filesystem::path& path) {
  return parse_obj(read_input_file(path, max_obj_file_bytes, {"an OBJ file", "the OBJ file"}), path.string());
}

}  // namespace clothsim
