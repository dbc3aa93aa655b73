#include "render/video_writer.hpp"

#include "io/interrupt.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <vector>

extern char** environ;

namespace tss::render {
namespace {

std::string errno_text() { return std::generic_category().message(errno); }

pid_t wait_for(pid_t child, int& status) {
  pid_t done;
  do {
    done = ::waitpid(child, &status, 0);
  } while (done < 0 && errno == EINTR);
  return done;
}

}  // namespace

VideoWriter::VideoWriter(std::filesystem::path path, int width, int height,
                         VideoOptions options)
    : path_(std::move(path)), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw std::invalid_argument("VideoWriter: frame size must be positive and even, got " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
  if (!(options.fps > 0.0) || !std::isfinite(options.fps)) {
    throw std::invalid_argument("VideoWriter: fps must be positive");
  }
  if (options.crf < 0 || options.crf > 51) {
    throw std::invalid_argument("VideoWriter: crf must be in 0..51");
  }
  temporary_ = path_;
  temporary_ += ".tmp" + std::to_string(::getpid());

  char fps[32];
  std::snprintf(fps, sizeof fps, "%.9g", options.fps);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  std::vector<std::string> args = {"ffmpeg", "-y", "-loglevel", "error", "-f", "rawvideo",
                                   "-pix_fmt", "rgb24", "-s", size, "-r", fps, "-i", "-",
                                   "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf",
                                   std::to_string(options.crf)};
  if (!options.preset.empty()) {
    args.push_back("-preset");
    args.push_back(options.preset);
  }
  // The temporary name has no .mp4 extension, so the container is named explicitly.
  args.insert(args.end(), {"-f", "mp4", temporary_.string()});
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);

  // A socket rather than a pipe: send(MSG_NOSIGNAL) reports a dead ffmpeg as EPIPE instead
  // of raising SIGPIPE, without touching the process's signal handling.
  int ends[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0) {
    throw std::runtime_error("VideoWriter: socketpair failed: " + errno_text());
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, ends[1], STDIN_FILENO);
  const int spawned = posix_spawnp(&child_, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(ends[1]);
  if (spawned != 0) {
    ::close(ends[0]);
    child_ = -1;
    throw std::runtime_error("VideoWriter: cannot start ffmpeg: " +
                             std::generic_category().message(spawned));
  }
  pipe_ = ends[0];
}

VideoWriter::~VideoWriter() { abort(); }

void VideoWriter::abort() noexcept {
  if (pipe_ >= 0) {
    ::close(pipe_);
    pipe_ = -1;
  }
  if (child_ > 0) {
    ::kill(child_, SIGKILL);
    int status = 0;
    wait_for(child_, status);
    child_ = -1;
  }
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
}

void VideoWriter::write(const Image& frame) {
  if (frame.width() != width_ || frame.height() != height_) {
    throw std::invalid_argument("VideoWriter: frame is " + std::to_string(frame.width()) + "x" +
                                std::to_string(frame.height()) + ", video is " +
                                std::to_string(width_) + "x" + std::to_string(height_));
  }
  if (pipe_ < 0) throw std::runtime_error("VideoWriter: write after finish");
  io::throw_if_interrupted();  // SIGINT/SIGTERM: unwinding stops ffmpeg and removes its file
  const std::uint8_t* data = frame.data();
  std::size_t left = frame.size_bytes();
  while (left > 0) {
    const ssize_t sent = ::send(pipe_, data, left, MSG_NOSIGNAL);
    if (sent < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("VideoWriter: ffmpeg stopped reading frames for " +
                               path_.string() + ": " + errno_text());
    }
    data += sent;
    left -= static_cast<std::size_t>(sent);
  }
  ++frames_;
}

void VideoWriter::finish() {
  if (child_ <= 0) throw std::runtime_error("VideoWriter: finish called twice");
  ::close(pipe_);
  pipe_ = -1;
  int status = 0;
  const pid_t done = wait_for(child_, status);
  child_ = -1;
  std::error_code error;
  const bool ok = done > 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0 && frames_ > 0;
  if (ok) std::filesystem::rename(temporary_, path_, error);
  if (!ok || error) {
    std::filesystem::remove(temporary_, error);
    throw std::runtime_error("VideoWriter: encoding " + path_.string() + " failed" +
                             (frames_ == 0 ? std::string(" (no frames)") : std::string()));
  }
}

}  // namespace tss::render
