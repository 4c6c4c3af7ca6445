#pragma once
// Capturing what the viewer shows: numbered PNG frames, and a video made from
// them by ffmpeg when it is on PATH (found at run time, run in the background
// so the window keeps drawing). No GL: tested without a window. docs/capture.md.
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace clothsim {

// The numbered files of one recording: DIR/frame_000000.png, frame_000001.png, ...
class PngSequence {
 public:
  explicit PngSequence(std::filesystem::path dir);  // creates dir; throws ExportError
  std::filesystem::path next();  // the next frame's path (counted as written)
  const std::filesystem::path& dir() const { return dir_; }
  long frames() const { return frames_; }

 private:
  std::filesystem::path dir_;
  long frames_ = 0;
};

// `name` in the directories of `path_list` (a PATH value, ':'-separated; an
// empty entry is the current directory), executable; empty when none is.
std::filesystem::path find_on_path(const std::string& name, const std::string& path_list);
// find_on_path("ffmpeg", $PATH).
std::filesystem::path find_ffmpeg();

// The video of a recording: DIR/video.mp4.
std::filesystem::path video_path(const std::filesystem::path& png_dir);
// ffmpeg's arguments (after the program name) turning DIR/frame_%06d.png at
// `fps` frames/s into `output`: H.264-compatible yuv420p, even width and height.
std::vector<std::string> ffmpeg_arguments(const std::filesystem::path& png_dir, int fps,
                                          const std::filesystem::path& output);

// Runs ffmpeg on a finished recording in a child process and reports how it went.
class VideoEncoder {
 public:
  enum class State { idle, unavailable, running, done, failed };

  VideoEncoder() = default;
  ~VideoEncoder();  // waits for a running ffmpeg
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Starts `ffmpeg` (a path; empty: not installed, the state says so) on the
  // frames of `png_dir`; its output goes to DIR/ffmpeg.log. Returns at once.
  void start(const std::filesystem::path& ffmpeg, const std::filesystem::path& png_dir, int fps);
  // Checks on the child without blocking; call once per frame.
  void poll();
  // Blocks until the child has exited (the end of a scripted run).
  void wait();

  State state() const { return state_; }
  // One line for the panel and the terminal: what happened, with the paths.
  const std::string& message() const { return message_; }

 private:
  void finish(int wait_status);

  State state_ = State::idle;
  std::string message_;
  pid_t child_ = -1;
  std::filesystem::path output_, log_;
};

}  // namespace clothsim
