// Capture without a window: PNG numbering, finding ffmpeg on PATH, its
// arguments, and the background encoder driven by stub ffmpeg scripts.
#include "clothsim_viewer/capture.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "clothsim/errors.h"

namespace clothsim {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("clothsim_capture_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_script(const fs::path& path, const std::string& body) {
  std::ofstream(path) << "#!/bin/sh\n" << body;
  ::chmod(path.c_str(), 0755);
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Capture, PngSequenceNumbersFramesFromZero) {
  const fs::path dir = fresh_dir("png") / "rec";
  PngSequence seq(dir);
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_EQ(seq.next(), dir / "frame_000000.png");
  EXPECT_EQ(seq.next(), dir / "frame_000001.png");
  EXPECT_EQ(seq.frames(), 2);
  std::ofstream(dir / "file") << "x";
  EXPECT_THROW(PngSequence(dir / "file" / "sub"), Error);
}

TEST(Capture, FindOnPathNeedsAnExecutableFile) {
  const fs::path dir = fresh_dir("path");
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  std::ofstream(dir / "a" / "ffmpeg") << "not executable";
  write_script(dir / "b" / "ffmpeg", "exit 0\n");
  EXPECT_EQ(find_on_path("ffmpeg", (dir / "a").string() + ":" + (dir / "b").string()), dir / "b" / "ffmpeg");
  EXPECT_TRUE(find_on_path("ffmpeg", (dir / "a").string()).empty());
  EXPECT_TRUE(find_on_path("ffmpeg", "").empty() || fs::exists("ffmpeg"));
}

TEST(Capture, FfmpegArgumentsReadTheNumberedPngsAtTheFrameRate) {
  const auto args = ffmpeg_arguments("/tmp/rec", 90, "/tmp/rec/video.mp4");
  const std::vector<std::string> expected = {"-y", "-loglevel", "error", "-framerate", "90", "-start_number", "0",
                                             "-i", "/tmp/rec/frame_%06d.png", "-vf",
                                             "scale=trunc(iw/2)*2:trunc(ih/2)*2", "-pix_fmt", "yuv420p",
                                             "/tmp/rec/video.mp4"};
  EXPECT_EQ(args, expected);
}

TEST(Capture, EncoderRunsFfmpegInTheBackgroundAndReportsTheVideo) {
  const fs::path dir = fresh_dir("encode");
  // the stub records its arguments, takes a while, then writes the last one (the output)
  write_script(dir / "ffmpeg", "for a in \"$@\"; do printf '%s\\n' \"$a\"; done > \"" + (dir / "args.txt").string() +
                                   "\"\nsleep 0.3\nfor a in \"$@\"; do out=\"$a\"; done\nprintf 'mp4' > \"$out\"\n");
  VideoEncoder enc;
  const auto t0 = std::chrono::steady_clock::now();
  enc.start(dir / "ffmpeg", dir, 30);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(250)) << "start() blocked";
  EXPECT_EQ(enc.state(), VideoEncoder::State::running);
  enc.poll();
  EXPECT_EQ(enc.state(), VideoEncoder::State::running);
  while (enc.state() == VideoEncoder::State::running) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    enc.poll();
  }
  EXPECT_EQ(enc.state(), VideoEncoder::State::done) << enc.message();
  EXPECT_EQ(enc.message(), "video saved to " + (dir / "video.mp4").string());
  EXPECT_EQ(read(dir / "video.mp4"), "mp4");
  std::string expected;
  for (const auto& a : ffmpeg_arguments(dir, 30, dir / "video.mp4")) expected += a + "\n";
  EXPECT_EQ(read(dir / "args.txt"), expected);
}

TEST(Capture, EncoderReportsAFailingFfmpegWithItsLog) {
  const fs::path dir = fresh_dir("fail");
  write_script(dir / "ffmpeg", "echo 'frame_%06d.png: No such file or directory' >&2\nexit 1\n");
  VideoEncoder enc;
  enc.start(dir / "ffmpeg", dir, 30);
  enc.wait();
  EXPECT_EQ(enc.state(), VideoEncoder::State::failed);
  EXPECT_NE(enc.message().find("exit code 1"), std::string::npos) << enc.message();
  EXPECT_NE(enc.message().find((dir / "ffmpeg.log").string()), std::string::npos) << enc.message();
  EXPECT_NE(read(dir / "ffmpeg.log").find("No such file"), std::string::npos);
}

TEST(Capture, WithoutFfmpegTheEncoderSaysSo) {
  VideoEncoder enc;
  enc.start({}, "/tmp/rec", 30);
  EXPECT_EQ(enc.state(), VideoEncoder::State::unavailable);
  EXPECT_EQ(enc.message(), "ffmpeg is not on PATH: no video; the frames stay as PNG in /tmp/rec");
}

}  // namespace
}  // namespace clothsim
