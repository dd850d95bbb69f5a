// files.cpp — atomic writes, safe reads, standard output (see files.h).
#include "io/files.h"

#include "io/messages.h"
#include "io/signals.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace gimbal {

namespace {

using Done = Result<bool>;

// The folder the temporary file goes in: the target's own, so that rename()
// stays on one file system and is atomic.
std::string folderOf(const std::string& path) {
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    return parent.empty() ? std::string(".") : parent.string();
}

// "" when `path` may be replaced or created, else why not.
std::string outputProblem(const std::string& path, const std::vector<FileIdentity>& inputs) {
    if (path.empty()) return "no file name given";
    if (path == "-") return "standard output is not supported as an output here; name a file";
    const std::string name = std::filesystem::path(path).filename().string();
    if (name.empty() || name == "." || name == "..") return "does not name a file";
    struct stat info {};
    if (::lstat(path.c_str(), &info) != 0) {
        const int error = errno;
        if (error == ENOENT) return {};
        return "cannot check the output: " + errnoText(error);
    }
    if (S_ISLNK(info.st_mode)) return "is a symbolic link, which is not followed; name the file itself";
    if (!S_ISREG(info.st_mode)) return notRegularProblem(info.st_mode) + "; it is not replaced";
    for (const FileIdentity& input : inputs) {
        if (input.device == info.st_dev && input.inode == info.st_ino)
            return "is the same file as the input " + input.path + "; it is not replaced";
    }
    return {};
}

std::string readProblem(int error) { return "cannot read: " + errnoText(error); }

// The first failure of a write to standard output, 0 while there is none,
// and whether anything was written at all (a program that printed nothing
// does not fail because its standard output is closed).
int gStdoutError = 0;
bool gStdoutUsed = false;

}  // namespace

// ------------------------------------------------------------------ inputs

std::optional<FileIdentity> identityOf(const std::string& path) {
    struct stat info {};
    if (path.empty() || ::stat(path.c_str(), &info) != 0) return std::nullopt;
    return FileIdentity{info.st_dev, info.st_ino, path};
}

std::string notRegularProblem(mode_t mode) {
    if (S_ISDIR(mode)) return "is a folder, not a file";
    if (S_ISFIFO(mode)) return "is a FIFO (named pipe), not a regular file";
    if (S_ISCHR(mode)) return "is a character device, not a regular file";
    if (S_ISBLK(mode)) return "is a block device, not a regular file";
    if (S_ISSOCK(mode)) return "is a socket, not a regular file";
    if (S_ISLNK(mode)) return "is a symbolic link, not a regular file";
    return "is not a regular file";
}

FileRead readRegularFile(const std::string& path, std::uint64_t maxBytes) {
    FileRead result;
    // O_NONBLOCK: opening a FIFO with no writer, or a serial device, returns
    // at once instead of waiting; the type check below then refuses it.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        const int error = errno;
        result.problem = error == ENOENT ? "file not found" : "cannot open: " + errnoText(error);
        return result;
    }
    struct stat info {};
    if (::fstat(fd, &info) != 0) {
        result.problem = readProblem(errno);
    } else if (!S_ISREG(info.st_mode)) {
        result.problem = notRegularProblem(info.st_mode);
    } else if (static_cast<std::uint64_t>(info.st_size) > maxBytes) {
        result.tooLarge = true;
        result.size = static_cast<std::uint64_t>(info.st_size);
    } else {
        // At most one byte past the limit: a file that grows while it is
        // read is refused the same way, without reading it all.
        result.bytes.reserve(static_cast<std::size_t>(info.st_size));
        char buffer[65536];
        while (result.bytes.size() <= maxBytes) {
            const std::size_t wanted =
                static_cast<std::size_t>(std::min<std::uint64_t>(sizeof buffer, maxBytes + 1 - result.bytes.size()));
            const ssize_t got = ::read(fd, buffer, wanted);
            if (got < 0 && errno == EINTR) continue;
            if (got < 0) {
                result.problem = readProblem(errno);
                break;
            }
            if (got == 0) break;
            result.bytes.append(buffer, static_cast<std::size_t>(got));
        }
        if (result.problem.empty() && result.bytes.size() > maxBytes) result.tooLarge = true;
    }
    ::close(fd);
    if (result.tooLarge) {
        result.problem = "the file is " +
                         (result.size > 0 ? std::to_string(result.size) : "more than " + std::to_string(maxBytes)) +
                         " bytes, over the limit of " + std::to_string(maxBytes) + " bytes";
    }
    if (!result.ok()) result.bytes.clear();
    return result;
}

// ----------------------------------------------------------------- outputs

Result<bool> checkOutputPath(const std::string& path, const std::vector<FileIdentity>& inputs) {
    const std::string problem = outputProblem(path, inputs);
    return problem.empty() ? Done::success(true) : Done::failure(problem);
}

Result<AtomicFile> AtomicFile::create(const std::string& path, const std::vector<FileIdentity>& inputs) {
    using Created = Result<AtomicFile>;
    if (const std::string problem = outputProblem(path, inputs); !problem.empty()) return Created::failure(problem);

    // A short name, so that a target whose own name is near the 255-byte
    // limit still has room for its temporary.
    const std::string folder = folderOf(path);
    std::string pattern = folder + "/.gimbal-XXXXXX";
    AtomicFile file;
    file.path_ = path;
    file.inputs_ = inputs;
    {
        // The file and its entry in the cleanup table come into being
        // together: no signal can fall between them.
        SignalsHeld held;
        file.fd_ = ::mkostemp(pattern.data(), O_CLOEXEC);
        if (file.fd_ < 0) {
            const int error = errno;
            return Created::failure("cannot create a temporary file in " + folder + ": " + errnoText(error));
        }
        file.temporary_ = pattern;
        file.slot_ = registerTemporaryFile(file.temporary_.c_str());
    }
    if (file.slot_ < 0) {
        file.abandon();
        return Created::failure("too many files being written at once");
    }

    // mkostemp makes the file 0600; give it the mode (and, best effort, the
    // owner) of the file it replaces, or what a new file would get.
    struct stat target {};
    if (::lstat(path.c_str(), &target) == 0 && S_ISREG(target.st_mode)) {
        if (target.st_uid != ::geteuid() || target.st_gid != ::getegid())
            (void)::fchown(file.fd_, target.st_uid, target.st_gid);
        (void)::fchmod(file.fd_, target.st_mode & 07777);
    } else {
        mode_t mask = 0;
        {
            SignalsHeld held;
            mask = ::umask(0);
            ::umask(mask);
        }
        (void)::fchmod(file.fd_, 0666 & ~mask);
    }
    return Created::success(std::move(file));
}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : path_(std::move(other.path_)),
      temporary_(std::move(other.temporary_)),
      inputs_(std::move(other.inputs_)),
      fd_(std::exchange(other.fd_, -1)),
      slot_(std::exchange(other.slot_, -1)) {
    other.temporary_.clear();
}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
    if (this != &other) {
        abandon();
        path_ = std::move(other.path_);
        temporary_ = std::move(other.temporary_);
        inputs_ = std::move(other.inputs_);
        fd_ = std::exchange(other.fd_, -1);
        slot_ = std::exchange(other.slot_, -1);
        other.temporary_.clear();
    }
    return *this;
}

AtomicFile::~AtomicFile() { abandon(); }

void AtomicFile::abandon() {
    if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
    }
    if (!temporary_.empty()) {
        SignalsHeld held;
        ::unlink(temporary_.c_str());
        unregisterTemporaryFile(slot_);
        temporary_.clear();
        slot_ = -1;
    }
}

Result<bool> AtomicFile::write(std::string_view bytes) {
    if (fd_ < 0) return Done::failure("writing failed: the file is closed");
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int error = errno;
            return Done::failure("writing failed: " + errnoText(error));
        }
        if (n == 0) return Done::failure("writing failed: no progress");
        bytes.remove_prefix(static_cast<std::size_t>(n));
    }
    return Done::success(true);
}

Result<bool> AtomicFile::commit() {
    if (temporary_.empty()) return Done::failure("nothing to commit");
    // errno is read right after the call that failed, before anything else
    // (closing, removing) can change it.
    auto failed = [this](const char* step, int error) {
        abandon();
        return Done::failure(std::string(step) + ": " + errnoText(error));
    };
    if (::fsync(fd_) != 0) return failed("flushing to disk failed", errno);
    const int fd = std::exchange(fd_, -1);
    if (::close(fd) != 0) return failed("closing the file failed", errno);
    // The target may have changed while the content was made (a FIFO put
    // in its place, say): check it once more, right before replacing it.
    if (const std::string problem = outputProblem(path_, inputs_); !problem.empty()) {
        abandon();
        return Done::failure(problem);
    }
    {
        SignalsHeld held;
        if (::rename(temporary_.c_str(), path_.c_str()) != 0) {
            const int error = errno;
            ::unlink(temporary_.c_str());
            unregisterTemporaryFile(slot_);
            temporary_.clear();
            slot_ = -1;
            return Done::failure("cannot replace the file: " + errnoText(error));
        }
        unregisterTemporaryFile(slot_);
        temporary_.clear();
        slot_ = -1;
    }
    // Make the rename durable. The new file is in place already, so this is
    // not reported as a failed write.
    const int dir = ::open(folderOf(path_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        (void)::fsync(dir);
        ::close(dir);
    }
    return Done::success(true);
}

Result<bool> writeFileAtomic(const std::string& path, std::string_view bytes, const std::vector<FileIdentity>& inputs) {
    auto file = AtomicFile::create(path, inputs);
    if (!file) return Done::failure(file.error());
    AtomicFile out = file.take();
    auto written = out.write(bytes);
    if (!written) return written;
    return out.commit();
}

// -------------------------------------------------------- standard output

void guardStandardStreams() {
    for (int fd = 0; fd <= 2; ++fd) {
        if (::fcntl(fd, F_GETFD) >= 0 || errno != EBADF) continue;
        // A closed descriptor would be handed to the next file opened, and
        // output meant for the terminal would land in a PNG. /dev/null takes
        // its place; what was meant for a closed stdout still fails.
        if (fd == 1) gStdoutError = EBADF;
        const int null = ::open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY);
        if (null >= 0 && null != fd) {
            ::dup2(null, fd);
            ::close(null);
        }
    }
}

bool writeStandardOutput(std::string_view text) {
    gStdoutUsed = true;
    if (gStdoutError != 0) return false;
    errno = 0;
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size()) {
        gStdoutError = errno != 0 ? errno : EIO;
        return false;
    }
    return true;
}

std::string finishStandardOutput() {
    if (!gStdoutUsed) return {};
    errno = 0;
    if (std::fflush(stdout) != 0 && gStdoutError == 0) gStdoutError = errno != 0 ? errno : EIO;
    if (std::ferror(stdout) != 0 && gStdoutError == 0) gStdoutError = EIO;
    errno = 0;
    // Closing reports what only the last write can tell (a network file
    // system, a full disk behind a pipe's end).
    if (std::fclose(stdout) != 0 && gStdoutError == 0) gStdoutError = errno != 0 ? errno : EIO;
    return gStdoutError == 0 ? std::string() : "standard output: " + errnoText(gStdoutError);
}

}  // namespace gimbal
