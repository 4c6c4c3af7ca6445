#pragma once
// The viewer's history: the states of the last simulated frames, in a ring
// bounded by time and memory (docs/viewer.md, "History"), to scrub back
// through while paused and to resume from. An entry holds everything the next
// step reads that the step or the mouse changes: the cloth state, the pins,
// the colliders' motions (drags are ramps in them) and the hints the step
// keeps in its workspace from one step to the next. No GL.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "clothsim/cloth_state.h"
#include "clothsim/step.h"
#include "clothsim/motion.h"

namespace clothsim {

struct HistoryEntry {
  long frame = 0;  // simulated frames since the start (or restart)
  ClothState state;
  std::vector<std::uint8_t> pinned;  // ClothModel::pinned, as the user left it (a held mass: its own pin)
  std::vector<Motion> motions;       // spheres, planes, boxes, capsules, meshes, in that order
  StepCarry carried;  // what the step leaves for the next (StepWorkspace::carried)

  std::size_t bytes() const;  // the memory its arrays hold
};

class StateHistory {
 public:
  static constexpr double max_seconds = 10.0;                       // s, simulated
  static constexpr std::size_t max_bytes = std::size_t(256) << 20;  // 256 MiB

  // Empties the ring.
  void clear();
  // How many frames the ring keeps for entries of `entry_bytes` at
  // `frames_per_sec`: the last max_seconds, or what fits in max_bytes if
  // fewer, and never fewer than 2 (the current frame and one to go back to).
  static std::size_t capacity(std::size_t entry_bytes, int frames_per_sec);

  // The entry to fill for the next frame, which must be one past the newest
  // (or any frame when empty). The oldest entries go when the ring is full;
  // their arrays are reused, so a full ring allocates nothing.
  HistoryEntry& push(long frame, std::size_t capacity);
  // Drops the entries after `frame` (resuming from a past frame).
  void drop_after(long frame);

  bool empty() const { return entries_.empty(); }
  std::size_t size() const { return entries_.size(); }
  long first_frame() const { return entries_.front().frame; }
  long last_frame() const { return entries_.back().frame; }
  bool contains(long frame) const { return !empty() && frame >= first_frame() && frame <= last_frame(); }
  // The entry of `frame`; contains(frame) must hold.
  const HistoryEntry& at(long frame) const {
    return entries_[static_cast<std::size_t>(frame - first_frame())];
  }
  std::size_t bytes() const;

 private:
  std::deque<HistoryEntry> entries_;
};

}  // namespace clothsim
