#pragma once
// Point caches: the cloth's vertex positions over time in one file, the way
// Blender's Mesh Cache modifier (and most 3D packages) play them back on a
// mesh with a fixed vertex count. The OBJ of frame 0 gives the topology.
//
// PC2 (little-endian): "POINTCACHE2\0", int32 version 1, int32 vertices,
// float32 start frame, float32 frames between samples, int32 samples, then
// per sample per vertex float32 x, y, z.
// MDD (big-endian): int32 samples, int32 vertices, float32 time of each
// sample (s), then per sample per vertex float32 x, y, z.
//
// Samples follow the OBJ sequence's rule (obj_sequence.h): the state the
// cache starts from, then every K-th simulated frame. Nothing appears at the
// path until finish(): the samples go to PATH.tmp (an MDD's also to
// PATH.samples.tmp, since its header lists every sample's time first), which
// finish() completes and renames; an error or a cache never finished removes them.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"

namespace clothsim {

enum class PointCacheFormat { pc2, mdd };

// "PC2" or "MDD", for messages.
const char* point_cache_format_name(PointCacheFormat format);

class PointCache {
 public:
  // Opens the temporary files and takes `state` as sample 0. Throws
  // ExportError naming the path and the system's reason, or Error when every < 1.
  PointCache(std::filesystem::path path, PointCacheFormat format, long every, const ClothModel& model,
             const ClothState& state);
  ~PointCache();
  PointCache(const PointCache&) = delete;
  PointCache& operator=(const PointCache&) = delete;

  // Call after each simulated frame: frame N is a sample when N is a multiple
  // of `every`. Returns whether it took one. A state whose vertex count is not
  // the cache's throws ExportError and abandons the cache (the formats hold
  // one count for every sample).
  bool after_frame(const ClothState& state);

  // Writes the header and moves the file into place. Throws ExportError (the
  // temporaries are then removed and the path is left as it was).
  void finish();

  const std::filesystem::path& path() const { return path_; }
  PointCacheFormat format() const { return format_; }
  int vertex_count() const { return vertex_count_; }
  long samples() const { return static_cast<long>(sample_times_.size()); }
  bool finished() const { return finished_; }

 private:
  void add_sample(const ClothState& state);
  void abandon();
  [[noreturn]] void fail(const std::string& reason);

  std::filesystem::path path_;
  PointCacheFormat format_;
  long every_ = 1;
  long frame_ = 0;
  int vertex_count_ = 0;
  std::vector<double> sample_times_;    // s, state.time of each sample
  std::filesystem::path samples_path_;  // where the samples are spooled
  std::FILE* samples_ = nullptr;
  std::vector<unsigned char> buffer_;  // one sample, encoded
  bool finished_ = false;
};

}  // namespace clothsim
