#include "headless/video.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

namespace gimbal {

namespace fs = std::filesystem;

Result<VideoFormat> videoFormatOf(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".mp4") return Result<VideoFormat>::success(VideoFormat::Mp4);
    if (ext == ".gif") return Result<VideoFormat>::success(VideoFormat::Gif);
    return Result<VideoFormat>::failure("--video: " + path + ": expected a file ending in .mp4 or .gif");
}

std::string findFfmpeg() {
    const char* path = std::getenv("PATH");
    if (path == nullptr) return {};
    const std::string all = path;
    std::size_t start = 0;
    while (start <= all.size()) {
        const std::size_t colon = std::min(all.find(':', start), all.size());
        const std::string folder = colon > start ? all.substr(start, colon - start) : ".";
        const std::string candidate = folder + "/ffmpeg";
        struct stat info {};
        if (::stat(candidate.c_str(), &info) == 0 && S_ISREG(info.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
            return candidate;
        start = colon + 1;
    }
    return {};
}

Result<std::unique_ptr<VideoWriter>> VideoWriter::open(const std::string& ffmpeg, const std::string& path,
                                                       VideoFormat format, int width, int height, int fps) {
    using Opened = Result<std::unique_ptr<VideoWriter>>;
    std::unique_ptr<VideoWriter> writer(new VideoWriter());
    writer->path_ = path;
    writer->width_ = width;
    writer->height_ = height;
    const fs::path target(path);
    writer->temporary_ =
        (target.parent_path() / ("." + target.filename().string() + "." + std::to_string(::getpid()) + ".tmp")).string();

    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    std::vector<std::string> args = {ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
                                     "-pix_fmt", "rgba", "-s", size, "-r", std::to_string(fps), "-i", "-"};
    if (format == VideoFormat::Mp4) {
        // yuv420p plays everywhere, and needs even sides.
        args.insert(args.end(), {"-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2", "-pix_fmt", "yuv420p", "-f", "mp4"});
    } else {
        // One palette for the whole clip, made from its own frames.
        args.insert(args.end(), {"-vf", "split[a][b];[a]palettegen[p];[b][p]paletteuse", "-f", "gif"});
    }
    args.push_back(writer->temporary_);

    int fds[2];
    if (::pipe(fds) != 0) return Opened::failure(std::string("--video: cannot make a pipe: ") + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        return Opened::failure(std::string("--video: cannot start ffmpeg: ") + std::strerror(errno));
    }
    if (pid == 0) {
        ::dup2(fds[0], 0);
        ::close(fds[0]);
        ::close(fds[1]);
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    ::close(fds[0]);
    writer->pipe_ = fds[1];
    writer->pid_ = pid;
    // A dying ffmpeg must give a write error here, not kill gimbal-render.
    std::signal(SIGPIPE, SIG_IGN);
    return Opened::success(std::move(writer));
}

VideoWriter::~VideoWriter() {
    if (pipe_ >= 0) ::close(pipe_);
    if (pid_ > 0) {
        int status = 0;
        ::waitpid(pid_, &status, 0);
    }
    std::error_code ec;
    if (!temporary_.empty()) fs::remove(temporary_, ec);
}

Result<bool> VideoWriter::add(const Image& frame) {
    if (frame.width != width_ || frame.height != height_)
        return Result<bool>::failure("--video: a frame of another size");
    const std::uint8_t* data = frame.rgba.data();
    std::size_t left = frame.rgba.size();
    while (left > 0) {
        const ssize_t written = ::write(pipe_, data, left);
        if (written < 0 && errno == EINTR) continue;
        if (written <= 0) return Result<bool>::failure("--video: ffmpeg stopped reading frames (see its message above)");
        data += written;
        left -= static_cast<std::size_t>(written);
    }
    return Result<bool>::success(true);
}

Result<bool> VideoWriter::finish() {
    ::close(pipe_);
    pipe_ = -1;
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return Result<bool>::failure("--video: ffmpeg failed (exit status " +
                                     std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)) +
                                     "); no clip was written");
    std::error_code ec;
    fs::rename(temporary_, path_, ec);
    if (ec) return Result<bool>::failure("--video: " + path_ + ": cannot write: " + ec.message());
    temporary_.clear();
    return Result<bool>::success(true);
}

}  // namespace gimbal
