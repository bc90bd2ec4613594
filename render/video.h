// An mp4 per view from the rendered frames, in real time, when ffmpeg is installed.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace wiresim::render {

struct VideoFrame {
  std::filesystem::path png;
  double time_s = 0.0;  // motion time the frame shows
};

inline constexpr int kVideoFramesPerSecond = 25;

// True when an `ffmpeg` executable is on PATH.
[[nodiscard]] bool video_encoder_available();

// Encodes frames (in time order, at least one) into `mp4` (H.264, yuv420p, constant 25 frames/s)
// so that it plays in real time: each frame stays on screen until the next one's time, however
// unevenly the solver's steps were spaced, and the last for one video frame. Runs ffmpeg without
// a shell, so no path can be misread as a command. Returns false with `error` set when ffmpeg
// fails or is missing.
bool encode_video(const std::vector<VideoFrame>& frames, const std::filesystem::path& mp4,
                  std::string& error);

}  // namespace wiresim::render
