#include "clothsim_viewer/capture.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>

#include "clothsim/errors.h"

extern char** environ;

namespace clothsim {

PngSequence::PngSequence(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_))
    throw ExportError("cannot create the recording directory " + dir_.string() + ": " +
                      (ec ? ec.message() : "not a directory"));
}

std::filesystem::path PngSequence::next() {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06ld.png", frames_++);
  return dir_ / name;
}

std::filesystem::path find_on_path(const std::string& name, const std::string& path_list) {
  std::size_t start = 0;
  while (start <= path_list.size()) {
    const std::size_t colon = std::min(path_list.find(':', start), path_list.size());
    const std::string entry = path_list.substr(start, colon - start);
    const std::filesystem::path candidate = std::filesystem::path(entry.empty() ? "." : entry) / name;
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = colon + 1;
  }
  return {};
}

std::filesystem::path find_ffmpeg() {
  const char* path = std::getenv("PATH");
  return find_on_path("ffmpeg", path ? path : "");
}

std::filesystem::path video_path(const std::filesystem::path& png_dir) { return png_dir / "video.mp4"; }

std::vector<std::string> ffmpeg_arguments(const std::filesystem::path& png_dir, int fps,
                                          const std::filesystem::path& output) {
  return {"-y", "-loglevel", "error", "-framerate", std::to_string(fps), "-start_number", "0",
          "-i", (png_dir / "frame_%06d.png").string(),
          // yuv420p needs even sizes; a resized window may not have them
          "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2", "-pix_fmt", "yuv420p", output.string()};
}

VideoEncoder::~VideoEncoder() { wait(); }

void VideoEncoder::start(const std::filesystem::path& ffmpeg, const std::filesystem::path& png_dir, int fps) {
  wait();  // one encoding at a time
  if (ffmpeg.empty()) {
    state_ = State::unavailable;
    message_ = "ffmpeg is not on PATH: no video; the frames stay as PNG in " + png_dir.string();
    return;
  }
  output_ = video_path(png_dir);
  log_ = png_dir / "ffmpeg.log";
  std::vector<std::string> args = ffmpeg_arguments(png_dir, fps, output_);
  args.insert(args.begin(), ffmpeg.string());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // posix_spawn, not fork: the GL driver's threads make fork-then-exec fragile
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  const int rc = posix_spawn(&child_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    child_ = -1;
    state_ = State::failed;
    message_ = "cannot run " + ffmpeg.string() + ": " + std::strerror(rc);
    return;
  }
  state_ = State::running;
  message_ = "ffmpeg is making " + output_.string() + " ...";
}

void VideoEncoder::poll() {
  if (child_ < 0) return;
  int status = 0;
  if (::waitpid(child_, &status, WNOHANG) == child_) finish(status);
}

void VideoEncoder::wait() {
  if (child_ < 0) return;
  int status = 0;
  while (::waitpid(child_, &status, 0) < 0 && errno == EINTR) {
  }
  finish(status);
}

void VideoEncoder::finish(int status) {
  child_ = -1;
  std::error_code ec;
  const bool made = std::filesystem::is_regular_file(output_, ec) && std::filesystem::file_size(output_, ec) > 0;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && made) {
    state_ = State::done;
    message_ = "video saved to " + output_.string();
  } else {
    state_ = State::failed;
    const std::string how = WIFEXITED(status) ? "exit code " + std::to_string(WEXITSTATUS(status))
                                              : "killed by signal " + std::to_string(WTERMSIG(status));
    message_ = "ffmpeg failed (" + how + (made ? "" : ", no video written") + "); see " + log_.string();
  }
}

}  // namespace clothsim
