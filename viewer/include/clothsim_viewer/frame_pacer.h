#pragma once
// Wall-clock pacing of the viewer (docs/viewer.md, "Pacing"): each displayed
// frame simulates as many fixed-length frames as the wall clock calls for,
// at `speed` simulated seconds per wall second. What is owed accumulates
// across displayed frames (an accumulator), so a 60 Hz and a 144 Hz display
// both play in real time. The stepping of one displayed frame stops at a wall
// budget (40 ms, or as long as the rest of the last displayed frame took when
// that was longer: stepping never takes the window's fps below half of what
// drawing alone allows); what is then still owed is dropped, so a machine too
// slow for the scene slows down smoothly instead of owing more every frame.
// No GL, no clock: the caller passes the times in.
#include <array>

namespace clothsim {

class FramePacer {
 public:
  // The speeds the panel and the - / = keys step through (simulated seconds per wall second).
  static constexpr std::array<double, 6> speeds = {0.125, 0.25, 0.5, 1.0, 2.0, 4.0};
  // A gap longer than this between displayed frames (the window was dragged, the
  // process stopped) counts as this long: it is not made up for.
  static constexpr double max_wall_gap = 0.5;  // s
  // Stepping stops within a displayed frame once it has taken this long, or
  // as long as the rest of the last displayed frame took if longer (the frame
  // that crosses it finishes), so the window stays responsive.
  static constexpr double stepping_budget = 0.04;  // s

  // Simulated seconds per wall second; must be > 0.
  void set_speed(double speed);
  double speed() const { return speed_; }
  // One step along `speeds` (+1 faster, -1 slower), clamped to its ends.
  void change_speed(int direction);

  // Forgets what is owed (after a pause, a restart, a new scene, a scrub).
  void reset();
  // A displayed frame begins, `wall_seconds` after the previous one began.
  // A gap past max_wall_gap counts in dropped_seconds().
  void start_display_frame(double wall_seconds);
  // Whether another simulated frame of `frame_seconds` is due, after
  // `stepping_seconds` of wall time spent stepping in this displayed frame.
  bool frame_due(double frame_seconds, double stepping_seconds) const;
  void frame_simulated(double frame_seconds);
  // The displayed frame's stepping is over, after `stepping_seconds`: a whole
  // frame still owed is dropped (the machine could not keep up) and counted in
  // dropped_seconds().
  void end_display_frame(double frame_seconds, double stepping_seconds);
  double budget_seconds() const { return budget_; }  // this displayed frame's stepping budget

  double owed_seconds() const { return owed_; }  // simulated seconds due, less than a frame after end
  // simulated seconds dropped since reset(): wall gaps past max_wall_gap, frames the budget left owed
  double dropped_seconds() const { return dropped_; }
  bool fell_behind() const { return fell_behind_; }  // the last displayed frame dropped time

 private:
  double speed_ = 1.0;
  double owed_ = 0.0;     // s, simulated
  double dropped_ = 0.0;  // s, simulated
  bool fell_behind_ = false;
  double last_stepping_ = 0.0;  // s, wall: the last displayed frame's stepping
  double budget_ = stepping_budget;
};

}  // namespace clothsim
