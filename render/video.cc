#include "render/video.h"

#include <cstdlib>
#include <fstream>
#include <string_view>

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

namespace wiresim::render {
namespace {

namespace fs = std::filesystem;

// Runs argv[0] from PATH with stdin closed off; returns its exit status (-1 if it did not run).
int run_program(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", 0, 0);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

// The concat demuxer quotes paths in single quotes; a quote inside is closed, escaped, reopened.
std::string concat_quoted(const fs::path& path) {
  std::string out = "'";
  for (const char c : path.string()) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

}  // namespace

bool video_encoder_available() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::string_view rest(path);
  while (!rest.empty()) {
    const size_t colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    if (!dir.empty() && access((fs::path(dir) / "ffmpeg").c_str(), X_OK) == 0) return true;
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return false;
}

bool encode_video(const std::vector<VideoFrame>& frames, const fs::path& mp4, std::string& error) {
  if (frames.empty()) {
    error = "no frames";
    return false;
  }
  // ffmpeg's concat list: every frame with the time until the next. The last frame is listed
  // twice because the demuxer ignores the duration of the final entry. The fps filter then
  // resamples onto the constant 25 frames/s grid (the -r output option miscounts here).
  const double frame_s = 1.0 / kVideoFramesPerSecond;
  const fs::path list = fs::path(mp4).replace_extension(".ffconcat");
  {
    std::ofstream out(list);
    out << "ffconcat version 1.0\n";
    for (size_t i = 0; i < frames.size(); ++i) {
      const double duration =
          i + 1 < frames.size() ? frames[i + 1].time_s - frames[i].time_s : frame_s;
      out << "file " << concat_quoted(fs::absolute(frames[i].png)) << "\n"
          << fmt::format("duration {:.6f}\n", duration);
    }
    out << "file " << concat_quoted(fs::absolute(frames.back().png)) << "\n";
    if (!out) {
      error = "cannot write " + list.string();
      return false;
    }
  }
  const int status =
      run_program({"ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-f", "concat", "-safe", "0",
                   "-i", list.string(), "-vf",
                   fmt::format("fps={},pad=ceil(iw/2)*2:ceil(ih/2)*2", kVideoFramesPerSecond),
                   "-pix_fmt", "yuv420p", "-c:v", "libx264", mp4.string()});
  fs::remove(list);
  if (status != 0) {
    error =
        status < 0 ? "ffmpeg could not be started" : fmt::format("ffmpeg exited with {}", status);
    fs::remove(mp4);
    return false;
  }
  return true;
}

}  // namespace wiresim::render
