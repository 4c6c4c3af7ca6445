#include "clothsim_viewer/frame_pacer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace clothsim {

void FramePacer::set_speed(double speed) {
  if (!(speed > 0) || !std::isfinite(speed))
    throw std::invalid_argument("the speed must be a finite number > 0");
  speed_ = speed;
}

void FramePacer::change_speed(int direction) {
  // the nearest listed speed, then one step along the list
  std::size_t k = 0;
  for (std::size_t i = 1; i < speeds.size(); ++i)
    if (std::abs(std::log(speeds[i] / speed_)) < std::abs(std::log(speeds[k] / speed_))) k = i;
  const long next = std::clamp<long>(static_cast<long>(k) + (direction > 0) - (direction < 0), 0,
                                     static_cast<long>(speeds.size()) - 1);
  speed_ = speeds[next];
}

void FramePacer::reset() {
  owed_ = 0.0;
  dropped_ = 0.0;
  fell_behind_ = false;
  last_stepping_ = 0.0;
  budget_ = stepping_budget;
}

void FramePacer::start_display_frame(double wall_seconds) {
  const double wall = std::max(wall_seconds, 0.0), counted = std::min(wall, max_wall_gap);
  owed_ += counted * speed_;
  dropped_ += (wall - counted) * speed_;
  // what the last displayed frame spent besides stepping (drawing, mostly)
  budget_ = std::max(stepping_budget, wall - last_stepping_);
}

bool FramePacer::frame_due(double frame_seconds, double stepping_seconds) const {
  // a tolerance of a millionth of a frame: owed time summed from many small
  // wall gaps rounds, and a frame due "exactly" must not slip to the next display
  return owed_ >= frame_seconds * (1.0 - 1e-6) && stepping_seconds < budget_;
}

void FramePacer::frame_simulated(double frame_seconds) { owed_ = std::max(owed_ - frame_seconds, 0.0); }

void FramePacer::end_display_frame(double frame_seconds, double stepping_seconds) {
  last_stepping_ = stepping_seconds;
  fell_behind_ = owed_ >= frame_seconds;
  if (!fell_behind_) return;
  // keep the fraction of a frame, drop the whole frames: the next display starts owing less than one
  const double keep = std::fmod(owed_, frame_seconds);
  dropped_ += owed_ - keep;
  owed_ = keep;
}

}  // namespace clothsim
