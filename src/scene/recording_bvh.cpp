// recording_bvh.cpp — the BVH reader (see recording.h): the hierarchy's
// joints and channels, then the motion rows, of which only the rotation
// channels of the chosen joint and its ancestors are kept.
#include "scene/recording.h"

#include "io/messages.h"
#include "io/numbers.h"

#include <array>
#include <cmath>
#include <utility>

namespace gimbal {

namespace {
namespace bvh {

std::string inQuotes(std::string_view text) { return "\"" + printable(text, 40) + "\""; }

struct Token {
    std::string_view text;  // empty at the end of the file
    std::size_t line = 1;
    std::size_t column = 1;
};

enum class Channel { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };
constexpr std::array<const char*, 6> kChannelNames{"Xposition", "Yposition", "Zposition",
                                                   "Xrotation", "Yrotation", "Zrotation"};

struct Joint {
    std::string name;
    int parent = -1;
    std::vector<Channel> channels;
    std::size_t firstValue = 0;  // of its channels in a motion row
};

class BvhReader {
public:
    BvhReader(std::string_view text, const std::string& source, const RecordingOptions& options)
        : text_(text), source_(source), options_(options) {}

    Result<Recording> read() {
        if (auto ok = expect("HIERARCHY"); !ok.ok()) return fail(ok.error());
        if (auto ok = expect("ROOT"); !ok.ok()) return fail(ok.error());
        if (auto ok = readJoint(-1, 1); !ok.ok()) return fail(ok.error());
        const Token motion = next();
        if (motion.text == "ROOT") return fail(at(motion, "a second ROOT: a file with one hierarchy is expected"));
        if (motion.text != "MOTION") return fail(at(motion, "expected MOTION, got " + describe(motion)));
        return readMotion();
    }

private:
    using Status = Result<bool>;
    static Status ok() { return Status::success(true); }
    Result<Recording> fail(const std::string& message) const { return Result<Recording>::failure(message); }

    std::string at(const Token& token, const std::string& problem) const {
        return source_ + ":" + std::to_string(token.line) + ":" + std::to_string(token.column) + ": " + problem;
    }
    static std::string describe(const Token& token) {
        return token.text.empty() ? std::string("the end of the file") : inQuotes(token.text);
    }

    Token next() {
        while (pos_ < text_.size()) {
            const char c = text_[pos_];
            if (c == '\n') {
                ++line_;
                lineStart_ = ++pos_;
            } else if (c == ' ' || c == '\t' || c == '\r') {
                ++pos_;
            } else {
                break;
            }
        }
        Token token;
        token.line = line_;
        token.column = pos_ - lineStart_ + 1;
        const std::size_t start = pos_;
        while (pos_ < text_.size() && text_[pos_] != ' ' && text_[pos_] != '\t' && text_[pos_] != '\r' &&
               text_[pos_] != '\n')
            ++pos_;
        token.text = text_.substr(start, pos_ - start);
        return token;
    }

    Status expect(std::string_view word) {
        const Token token = next();
        if (token.text == word) return ok();
        return Status::failure(at(token, "expected " + std::string(word) + ", got " + describe(token)));
    }

    Result<double> number(const Token& token, const std::string& what) const {
        double value = 0.0;
        const NumberError error = parseDecimalNumber(token.text, value);
        if (error == NumberError::None) return Result<double>::success(value);
        return Result<double>::failure(
            at(token, what + ": " + describe(token) +
                          (error == NumberError::OutOfRange ? " overflows a double (not a finite number)"
                                                            : " is not a decimal number")));
    }

    Status readOffset() {
        if (auto ok = expect("OFFSET"); !ok.ok()) return ok;
        for (int k = 0; k < 3; ++k) {
            const auto value = number(next(), "OFFSET");
            if (!value.ok()) return Status::failure(value.error());
        }
        return ok();
    }

    Status readJoint(int parent, std::size_t depth) {
        const Token name = next();
        if (name.text.empty() || name.text == "{")
            return Status::failure(at(name, "expected a joint name, got " + describe(name)));
        if (joints_.size() == kMaxBvhJoints)
            return Status::failure(at(name, "more than " + std::to_string(kMaxBvhJoints) + " joints"));
        if (depth > kMaxBvhDepth)
            return Status::failure(at(name, "joints nested deeper than " + std::to_string(kMaxBvhDepth) + " levels"));
        for (const Joint& other : joints_)
            if (other.name == name.text)
                return Status::failure(at(name, "joint " + inQuotes(name.text) + " named twice"));
        const int index = static_cast<int>(joints_.size());
        joints_.push_back({std::string(name.text), parent, {}, 0});
        if (auto ok = expect("{"); !ok.ok()) return ok;
        if (auto ok = readOffset(); !ok.ok()) return ok;
        if (auto ok = expect("CHANNELS"); !ok.ok()) return ok;
        const Token countToken = next();
        int count = 0;
        if (parseWholeNumber(countToken.text, 0, 6, count) != NumberError::None)
            return Status::failure(
                at(countToken, "CHANNELS: expected a count from 0 to 6, got " + describe(countToken)));
        std::vector<Channel> channels;
        for (int k = 0; k < count; ++k) {
            const Token channel = next();
            std::size_t found = kChannelNames.size();
            for (std::size_t c = 0; c < kChannelNames.size(); ++c)
                if (channel.text == kChannelNames[c]) found = c;
            if (found == kChannelNames.size())
                return Status::failure(at(channel, "unknown channel " + describe(channel) +
                                                       "; expected Xposition, Yposition, Zposition, Xrotation, "
                                                       "Yrotation or Zrotation"));
            for (Channel earlier : channels)
                if (earlier == static_cast<Channel>(found))
                    return Status::failure(at(channel, "channel " + describe(channel) + " listed twice"));
            channels.push_back(static_cast<Channel>(found));
        }
        joints_[static_cast<std::size_t>(index)].channels = std::move(channels);
        joints_[static_cast<std::size_t>(index)].firstValue = valuesPerFrame_;
        valuesPerFrame_ += static_cast<std::size_t>(count);
        for (;;) {
            const Token token = next();
            if (token.text == "}") return ok();
            if (token.text == "JOINT") {
                if (auto ok = readJoint(index, depth + 1); !ok.ok()) return ok;
            } else if (token.text == "End") {
                if (auto ok = expect("Site"); !ok.ok()) return ok;
                if (auto ok = expect("{"); !ok.ok()) return ok;
                if (auto ok = readOffset(); !ok.ok()) return ok;
                if (auto ok = expect("}"); !ok.ok()) return ok;
            } else {
                return Status::failure(at(token, "expected JOINT, End Site or } in joint " + inQuotes(name.text) +
                                                     ", got " + describe(token)));
            }
        }
    }

    std::string jointList() const {
        std::string list;
        for (const Joint& joint : joints_) list += (list.empty() ? "" : ", ") + joint.name;
        return printable(list, 120);
    }

    Result<Recording> readMotion() {
        // The joint followed, and the chain from the root down to it.
        int chosen = 0;
        if (!options_.joint.empty()) {
            chosen = -1;
            for (std::size_t n = 0; n < joints_.size(); ++n)
                if (joints_[n].name == options_.joint) chosen = static_cast<int>(n);
            if (chosen < 0)
                return fail(source_ + ": joint " + inQuotes(options_.joint) +
                            " is not in the hierarchy; its joints are " + jointList());
        }
        std::vector<int> chain;
        for (int j = chosen; j >= 0; j = joints_[static_cast<std::size_t>(j)].parent) chain.insert(chain.begin(), j);

        if (auto ok = expect("Frames:"); !ok.ok()) return fail(ok.error());
        const Token framesToken = next();
        long long frames = 0;
        const NumberError framesError =
            parseWholeNumber(framesToken.text, 0, static_cast<long long>(options_.maxSamples), frames);
        if (framesError == NumberError::OutOfRange)
            return fail(at(framesToken, "Frames: " + describe(framesToken) + " is more than the limit of " +
                                            std::to_string(options_.maxSamples) + " frames"));
        if (framesError != NumberError::None)
            return fail(at(framesToken, "Frames: expected a whole number, got " + describe(framesToken)));
        if (frames == 0) return fail(at(framesToken, "Frames: 0: the recording has no frames"));
        if (auto ok = expect("Frame"); !ok.ok()) return fail(ok.error());
        if (auto ok = expect("Time:"); !ok.ok()) return fail(ok.error());
        const Token timeToken = next();
        const auto frameTime = number(timeToken, "Frame Time");
        if (!frameTime.ok()) return fail(frameTime.error());
        // At most a day a frame, so that every frame's time stays finite.
        if (!(frameTime.value() > 0.0 && frameTime.value() <= kMaxBvhFrameTimeS))
            return fail(at(timeToken,
                           "Frame Time: " + describe(timeToken) + " is not a positive number of seconds up to 86400"));

        Recording recording;
        recording.format = RecordingFormat::Bvh;
        recording.source = source_;
        recording.joint = joints_[static_cast<std::size_t>(chosen)].name;
        for (const Joint& joint : joints_) recording.joints.push_back(joint.name);
        // Reserve no more than the text can hold: two bytes a value at least.
        const std::size_t room = (text_.size() - pos_) / (2 * std::max<std::size_t>(valuesPerFrame_, 1)) + 1;
        recording.samples.reserve(std::min(static_cast<std::size_t>(frames), room));

        // For each value of a row: the joint it belongs to.
        std::vector<std::size_t> ownerOf(valuesPerFrame_);
        for (std::size_t j = 0; j < joints_.size(); ++j)
            for (std::size_t c = 0; c < joints_[j].channels.size(); ++c) ownerOf[joints_[j].firstValue + c] = j;

        std::vector<double> row(valuesPerFrame_);
        for (long long frame = 0; frame < frames; ++frame) {
            for (std::size_t v = 0; v < valuesPerFrame_; ++v) {
                const Token token = next();
                const Joint& joint = joints_[ownerOf[v]];
                const Channel channel = joint.channels[v - joint.firstValue];
                if (token.text.empty())
                    return fail(source_ + ": joint " + joint.name + ", frame " + std::to_string(frame + 1) +
                                ": the MOTION section ends here (no " +
                                kChannelNames[static_cast<std::size_t>(channel)] + "); Frames: says " +
                                std::to_string(frames));
                const auto value = number(token, "joint " + joint.name + ", frame " + std::to_string(frame + 1) + ", " +
                                                     kChannelNames[static_cast<std::size_t>(channel)]);
                if (!value.ok()) return fail(value.error());
                row[v] = value.value();
            }
            recording.samples.push_back({static_cast<double>(frame) * frameTime.value(), orientation(chain, row)});
        }
        const Token extra = next();
        if (!extra.text.empty())
            return fail(at(extra, "a value after the last frame: Frames: says " + std::to_string(frames)));
        return Result<Recording>::success(std::move(recording));
    }

    // The chain's rotations in BVH axes, root first, each joint's channels in
    // their order; then in ours (recording.h).
    Quat orientation(const std::vector<int>& chain, const std::vector<double>& row) const {
        Quat q(1, 0, 0, 0);
        for (int j : chain) {
            const Joint& joint = joints_[static_cast<std::size_t>(j)];
            for (std::size_t c = 0; c < joint.channels.size(); ++c) {
                const double angleRad = degToRad(row[joint.firstValue + c]);
                switch (joint.channels[c]) {
                    case Channel::Xrotation: q = q * quatAbout(Axis::X, angleRad); break;
                    case Channel::Yrotation: q = q * quatAbout(Axis::Y, angleRad); break;
                    case Channel::Zrotation: q = q * quatAbout(Axis::Z, angleRad); break;
                    default: break;
                }
            }
        }
        // det kBvhFromOurs = +1: the vector part maps as a vector.
        const glm::dvec3 v = glm::transpose(kBvhFromOurs) * glm::dvec3(q.x, q.y, q.z);
        const Quat ours(q.w, v.x, v.y, v.z);
        return ours / norm(ours);
    }

    std::string_view text_;
    const std::string& source_;
    const RecordingOptions& options_;
    std::size_t pos_ = 0;
    std::size_t line_ = 1;
    std::size_t lineStart_ = 0;
    std::vector<Joint> joints_;
    std::size_t valuesPerFrame_ = 0;
};

}  // namespace bvh
}  // namespace

Result<Recording> parseBvhRecording(std::string_view text, const std::string& source, const RecordingOptions& options) {
    if (text.size() > kMaxRecordingBytes)
        return Result<Recording>::failure(source + ": " + recordingSizeProblem(std::to_string(text.size())));
    return bvh::BvhReader(text, source, options).read();
}

}  // namespace gimbal
