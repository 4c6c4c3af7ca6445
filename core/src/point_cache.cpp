#include "clothsim/point_cache.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <system_error>

#include "clothsim/errors.h"

namespace clothsim {
namespace {

constexpr std::size_t pc2_header_bytes = 32;

// The formats fix the byte order, whatever the machine's.
void put_u32(std::vector<unsigned char>& out, std::uint32_t v, bool big_endian) {
  for (int k = 0; k < 4; ++k) {
    const int shift = big_endian ? 24 - 8 * k : 8 * k;
    out.push_back(static_cast<unsigned char>(v >> shift));
  }
}
void put_i32(std::vector<unsigned char>& out, std::int32_t v, bool big_endian) {
  put_u32(out, static_cast<std::uint32_t>(v), big_endian);
}
void put_f32(std::vector<unsigned char>& out, double v, bool big_endian) {
  // memcpy, not std::bit_cast: emscripten 3.1.6's libc++ (the browser build) has none
  const float f = static_cast<float>(v);
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  put_u32(out, bits, big_endian);
}

bool write_all(std::FILE* f, const std::vector<unsigned char>& bytes) {
  return std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
}

std::filesystem::path with_suffix(const std::filesystem::path& path, const char* suffix) {
  return path.string() + suffix;
}

}  // namespace

const char* point_cache_format_name(PointCacheFormat format) {
  return format == PointCacheFormat::pc2 ? "PC2" : "MDD";
}

PointCache::PointCache(std::filesystem::path path, PointCacheFormat format, long every,
                       const ClothModel& model, const ClothState& state)
    : path_(std::move(path)), format_(format), every_(every), vertex_count_(model.particle_count) {
  if (every_ < 1) throw Error("--every must be >= 1");
  samples_path_ = with_suffix(path_, format_ == PointCacheFormat::pc2 ? ".tmp" : ".samples.tmp");
  samples_ = std::fopen(samples_path_.c_str(), "wb");
  if (!samples_) throw ExportError("cannot write " + path_.string() + ": " + std::strerror(errno));
  if (format_ == PointCacheFormat::pc2) {
    // a placeholder: finish() writes the header once the sample count is known
    const std::vector<unsigned char> zeros(pc2_header_bytes, 0);
    if (!write_all(samples_, zeros)) fail(std::strerror(errno));
  }
  buffer_.reserve(static_cast<std::size_t>(vertex_count_) * 12);
  add_sample(state);
}

PointCache::~PointCache() {
  if (!finished_) abandon();
}

bool PointCache::after_frame(const ClothState& state) {
  ++frame_;
  if (frame_ % every_ != 0) return false;
  add_sample(state);
  return true;
}

void PointCache::add_sample(const ClothState& state) {
  if (!samples_) fail("the cache was abandoned after an error");
  if (state.particle_count() != vertex_count_) {
    fail("the cloth now has " + std::to_string(state.particle_count()) + " vertices, the cache " +
         std::to_string(vertex_count_) + "; a " + point_cache_format_name(format_) +
         " cache holds one vertex count for every sample");
  }
  const bool big_endian = format_ == PointCacheFormat::mdd;
  buffer_.clear();
  for (int i = 0; i < vertex_count_; ++i)
    for (int axis = 0; axis < 3; ++axis) put_f32(buffer_, state.position[axis][i], big_endian);
  if (!write_all(samples_, buffer_)) fail(std::strerror(errno));
  sample_times_.push_back(state.time);
}

void PointCache::finish() {
  if (finished_) return;
  if (!samples_) fail("the cache was abandoned after an error");
  const auto count = static_cast<std::int32_t>(sample_times_.size());
  std::vector<unsigned char> header;
  std::FILE* out = nullptr;
  const std::filesystem::path tmp = with_suffix(path_, ".tmp");
  if (format_ == PointCacheFormat::pc2) {
    const char signature[12] = "POINTCACHE2";
    header.insert(header.end(), signature, signature + 12);
    put_i32(header, 1, false);
    put_i32(header, vertex_count_, false);
    put_f32(header, 0.0, false);                          // the first sample is frame 0
    put_f32(header, static_cast<double>(every_), false);  // frames from one sample to the next
    put_i32(header, count, false);
    out = samples_;  // the samples follow the placeholder in PATH.tmp already
    if (std::fseek(out, 0, SEEK_SET) != 0 || !write_all(out, header)) fail(std::strerror(errno));
  } else {
    put_i32(header, count, true);
    put_i32(header, vertex_count_, true);
    for (double t : sample_times_) put_f32(header, t, true);
    if (std::fclose(samples_) != 0) {
      samples_ = nullptr;
      fail(std::strerror(errno));
    }
    samples_ = nullptr;
    out = std::fopen(tmp.c_str(), "wb");
    if (!out) fail(std::strerror(errno));
    std::FILE* in = std::fopen(samples_path_.c_str(), "rb");
    bool ok = in && write_all(out, header);
    std::vector<unsigned char> chunk(1 << 16);
    while (ok) {
      const std::size_t n = std::fread(chunk.data(), 1, chunk.size(), in);
      if (n == 0) break;
      ok = std::fwrite(chunk.data(), 1, n, out) == n;
    }
    if (in && std::ferror(in)) ok = false;  // a read error also ends the loop above
    const int err = errno;
    if (in) std::fclose(in);
    samples_ = out;  // closed, or removed on failure, below
    if (!ok) fail(std::strerror(err));
  }
  // a full disk often shows only when the file is closed
  const bool closed = std::fclose(samples_) == 0;
  samples_ = nullptr;
  if (!closed) fail(std::strerror(errno));
  std::error_code ec;
  std::filesystem::rename(tmp, path_, ec);
  if (ec) fail(ec.message());
  if (format_ == PointCacheFormat::mdd) std::filesystem::remove(samples_path_, ec);
  finished_ = true;
}

void PointCache::abandon() {
  if (samples_) std::fclose(samples_);
  samples_ = nullptr;
  std::error_code ec;
  std::filesystem::remove(samples_path_, ec);
  std::filesystem::remove(with_suffix(path_, ".tmp"), ec);
}

void PointCache::fail(const std::string& reason) {
  abandon();
  throw ExportError("cannot write " + path_.string() + ": " + reason);
}

}  // namespace clothsim
