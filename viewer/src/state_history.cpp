#include "clothsim_viewer/state_history.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace clothsim {
namespace {
template <class T>
std::size_t array_bytes(const std::vector<T>& v) {
  return v.size() * sizeof(T);
}
}  // namespace

std::size_t HistoryEntry::bytes() const {
  std::size_t n = sizeof(HistoryEntry) + array_bytes(pinned) + array_bytes(motions) +
                  array_bytes(carried.bucket_touched_last_step);
  for (int axis = 0; axis < 3; ++axis)
    n += array_bytes(state.position[axis]) + array_bytes(state.last_position[axis]);
  for (const auto& mask : state.spring_alive) n += array_bytes(mask);
  return n;
}

void StateHistory::clear() { entries_.clear(); }

std::size_t StateHistory::capacity(std::size_t entry_bytes, int frames_per_sec) {
  const auto by_time = static_cast<std::size_t>(std::floor(max_seconds * std::max(frames_per_sec, 1))) + 1;
  const std::size_t by_memory = max_bytes / std::max<std::size_t>(entry_bytes, 1);
  return std::max<std::size_t>(std::min(by_time, by_memory), 2);
}

HistoryEntry& StateHistory::push(long frame, std::size_t capacity) {
  if (!empty() && frame != last_frame() + 1)
    throw std::logic_error("StateHistory::push: frame " + std::to_string(frame) + " does not follow " +
                           std::to_string(last_frame()));
  capacity = std::max<std::size_t>(capacity, 1);
  HistoryEntry recycled;
  while (entries_.size() >= capacity) {
    recycled = std::move(entries_.front());
    entries_.pop_front();
  }
  entries_.push_back(std::move(recycled));
  entries_.back().frame = frame;
  return entries_.back();
}

void StateHistory::drop_after(long frame) {
  while (!empty() && last_frame() > frame) entries_.pop_back();
}

std::size_t StateHistory::bytes() const {
  std::size_t n = 0;
  for (const HistoryEntry& e : entries_) n += e.bytes();
  return n;
}

}  // namespace clothsim
