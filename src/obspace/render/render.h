// Offscreen frames of a task with MuJoCo's renderer in a headless OpenGL
// context, and video files of them (docs/render.md).
//
// The context is OSMesa (Mesa's software renderer, Debian's libosmesa6),
// loaded when the first Renderer is made: it needs no GPU and no display.
// Nothing here runs unless a frame is asked for, and a frame is drawn from a
// copy of the env's mjData, so rendering changes no simulation number.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace obspace {

struct RenderOptions {
  int width = 480, height = 360;
  // "" = a camera that tracks the robot's root body from the side; else the
  // name of one of the model's <camera>s.
  std::string camera;
};

// One RGB frame, rows top to bottom, (height x width x 3) bytes.
struct Frame {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
};

class Renderer {
 public:
  // Makes the GL context and MuJoCo's render context for `m`. Throws
  // std::runtime_error with one line naming what is missing (OSMesa's
  // library, a context) and std::invalid_argument for a bad size or an
  // unknown camera (listing the model's cameras).
  Renderer(const mjModel& m, RenderOptions opt = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws `d` (a state of the model given at construction); `caption`, if
  // not empty, is written in the top-left corner.
  Frame Render(const mjData& d, const std::string& caption = "");

  const RenderOptions& options() const { return opt_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RenderOptions opt_;
};

// Writes frames to a video file, by its extension: .mp4 (H.264), .webm
// (VP9), .gif, or to numbered PNG files (a path ending in %05d.png),
// through Debian's ffmpeg (a child process fed raw frames).
class VideoWriter {
 public:
  // Throws std::invalid_argument for an unknown extension and
  // std::runtime_error when ffmpeg cannot be started.
  VideoWriter(const std::string& path, int width, int height, double fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;
  void Add(const Frame& f);
  // Finishes the file; throws std::runtime_error naming ffmpeg's error when
  // it failed. The file is written under a temporary name and renamed into
  // place, so a failure leaves no partial video.
  void Close();
  int frames() const { return frames_; }

 private:
  std::string path_, tmp_, log_;
  int width_, height_;
  FILE* pipe_ = nullptr;
  int frames_ = 0;
};

// The video formats VideoWriter writes, for error messages: ".mp4, .webm, .gif".
std::string VideoFormats();

}  // namespace obspace

namespace obspace {

// A short video of a trained policy (report clips).
struct ClipOptions {
  int width = 160, height = 120;
  double max_fps = 25.0;  // frames are every k-th control step so that fps <= max_fps
  int max_frames = 120;   // the episode runs on for its return; frames stop here (about 5 s)
  uint64_t seed = 0;      // the episode's reset seed
  bool caption = true;
};
struct Clip {
  double episode_return = 0.0;
  int64_t length = 0;
  int frames = 0;
  double fps = 0.0;
};
// One deterministic episode of the policy in `policy_dir` (a run or trial
// folder: rl/robustness.h LoadPolicy) written to `path` (.webm, .mp4, .gif).
Clip RecordClip(const std::string& policy_dir, const std::string& path, const ClipOptions& opt = {});

}  // namespace obspace
