// video.h — a clip for slides from gimbal-render's frames: raw RGBA frames
// piped into ffmpeg, which encodes them as MP4 (H.264 where ffmpeg has it)
// or GIF. ffmpeg is optional: it is looked up on PATH, never installed.
//
// The clip is written to a hidden temporary file in the target's folder and
// renamed over the target only when ffmpeg succeeded, so a failed encode
// leaves no file behind (and an old file untouched).
#pragma once

#include "core/result.h"
#include "render/image.h"

#include <memory>
#include <string>

namespace gimbal {

enum class VideoFormat { Mp4, Gif };

// From OUT's extension: .mp4 or .gif (any case); otherwise an error.
Result<VideoFormat> videoFormatOf(const std::string& path);

// The first executable `ffmpeg` in PATH, or "" when there is none.
std::string findFfmpeg();

class VideoWriter {
public:
    // Starts ffmpeg for frames of width × height at `fps`.
    static Result<std::unique_ptr<VideoWriter>> open(const std::string& ffmpeg, const std::string& path,
                                                     VideoFormat format, int width, int height, int fps);
    ~VideoWriter();
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;

    Result<bool> add(const Image& frame);
    // Waits for ffmpeg and renames the clip into place.
    Result<bool> finish();

private:
    VideoWriter() = default;
    std::string path_;
    std::string temporary_;
    int width_ = 0;
    int height_ = 0;
    int pipe_ = -1;
    int pid_ = -1;
};

}  // namespace gimbal
