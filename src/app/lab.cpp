#include "app/lab.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <optional>

#include "app/command_line.h"
#include "app/keys.h"
#include "app/presets.h"
#include "app/tour.h"
#include "assets/builtin_models.h"
#include "assets/gltf_loader.h"
#include "io/messages.h"
#include "io/paths.h"
#include "scene/scene_json.h"

namespace gimbal {

namespace {

namespace fs = std::filesystem;

constexpr double kMaxSliderDeg = 1e6;  // the scene format's bound on angles

// A plain start (no scene, no tour) says what to do first, as every preset
// and step does.
constexpr const char* kPlainStartCaption =
    "Drag β towards 90° (or press W until it stops): two rings fall into one plane and α and γ turn the left "
    "sword about one axis, while the right one turns as each slider says. F1: keys.";

std::string lowerExtension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

std::string absolute(const std::string& path) {
    std::error_code ec;
    return path.empty() ? "" : fs::absolute(path, ec).string();
}

// std::visit with one lambda per command type.
template <class... Fs>
struct Overloaded : Fs... {
    using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

}  // namespace

Lab::Lab() {
    for (const Preset& preset : presets()) panel_.presetNames.push_back(preset.label);
}

Result<bool> Lab::start(const std::string& scenePath, const std::string& modelPath) {
    if (!scenePath.empty()) {
        auto loaded = readSceneFile(scenePath);
        if (!loaded) return Result<bool>::failure(loaded.error());
        for (const std::string& warning : loaded.value().warnings) emit(effect::PrintLine{"warning: " + warning});
        if (!loaded.value().warnings.empty()) showMessage(panel_, MessageKind::Note, loaded.value().warnings.front());
        scene_ = loaded.value().scene;
        scenePath_ = scenePath;
        panel_.filePath = scenePath;
    } else {
        scene_.caption = kPlainStartCaption;
    }
    homeCamera_ = scene_.camera;
    auto shown = modelToShow(modelPath, scenePath, scene_);
    if (!shown) return Result<bool>::failure(shown.error());
    ModelSource source = shown.take();
    auto body = loadSource(source);
    if (!body) return Result<bool>::failure(body.error());
    source.path = absolute(source.path);
    own_ = source;
    showBody(source, body.take());
    setTitle();
    refreshDerived(scene_);
    return Result<bool>::success(true);
}

bool Lab::resumeTourAt(int index) {
    if (index < 0 || index >= static_cast<int>(tourSteps().size())) return false;
    tourIndex_ = index;
    lastTourIndex_ = index;
    panel_.presetIndex = -1;
    setTitle();
    return true;
}

std::vector<Effect> Lab::takeEffects() {
    std::vector<Effect> taken;
    taken.swap(effects_);
    return taken;
}

void Lab::note(const std::string& text) {
    showMessage(panel_, MessageKind::Note, text);
    emit(effect::PrintLine{text});
}

void Lab::error(const std::string& text) {
    showMessage(panel_, MessageKind::Error, text);
    emit(effect::PrintLine{"error: " + text});
}

bool Lab::advance(double playSeconds, double wallSeconds) {
    advancePlay(scene_, playSeconds);
    // A note that fades or a jump highlight that ends changes the picture.
    const bool hadNote = !panel_.message.empty();
    const bool hadHighlight = panel_.jumpHighlightSeconds > 0.0;
    advancePanelTimers(panel_, wallSeconds);
    return (hadNote && panel_.message.empty()) || (hadHighlight && panel_.jumpHighlightSeconds <= 0.0);
}

void Lab::recordHistory() {
    if (recordQuatSide(history_, scene_)) panel_.jumpHighlightSeconds = kJumpHighlightSeconds;
}

std::vector<FileIdentity> Lab::inputFiles() const {
    std::vector<FileIdentity> inputs;
    for (const std::string& path : {scenePath_, shown_.path}) {
        if (auto identity = identityOf(path)) inputs.push_back(*identity);
    }
    return inputs;
}

void Lab::setTitle() {
    emit(effect::SetTitle{
        scenePath_.empty() ? kLabTitle : std::string(kLabTitle) + " — " + fs::path(scenePath_).filename().string()});
}

void Lab::execute(const Command& command) {
    std::visit(
        Overloaded{
            [&](const cmd::SetSlider& c) {
                if (anglesIdle("α, β, γ do not act here")) return;
                const Quat before = scene_.quatState;
                moveSlider(scene_, c.slider, std::clamp(c.deg, -kMaxSliderDeg, kMaxSliderDeg));
                recordSphereTrail(scene_, before);
            },
            [&](const cmd::NudgeSlider& c) {
                if (anglesIdle("α, β, γ do not act here")) return;
                const double current = scene_.eulerDeg[c.slider];
                double next = current + c.deg;
                const SliderRange range = sliderRange(scene_.sequence, c.slider);
                // A key stops at the slider's end (β at a lock); a value typed
                // beyond the ends stays free to move.
                if (!c.beyondRange && current >= range.minDeg && current <= range.maxDeg)
                    next = std::clamp(next, range.minDeg, range.maxDeg);
                const Quat before = scene_.quatState;
                moveSlider(scene_, c.slider, std::clamp(next, -kMaxSliderDeg, kMaxSliderDeg));
                recordSphereTrail(scene_, before);
            },
            [&](const cmd::SetSequence& c) {
                if (c.sequence != scene_.sequence) leaveSetUp();
                setSequence(scene_, c.sequence);
                history_.clear();
            },
            [&](const cmd::SetSliderAxes& c) { scene_.sliderAxes = c.axes; },
            [&](const cmd::ToggleSliderAxes&) {
                scene_.sliderAxes = scene_.sliderAxes == SliderAxes::World ? SliderAxes::Body : SliderAxes::World;
            },
            [&](const cmd::ToggleFrame&) {
                const EulerSeq& s = scene_.sequence;
                setSequence(scene_, EulerSeq(s.axis(0), s.axis(1), s.axis(2),
                                             s.isIntrinsic() ? EulerFrame::Extrinsic : EulerFrame::Intrinsic));
                leaveSetUp();
                history_.clear();
            },
            [&](const cmd::SyncQuatToEuler&) {
                if (anglesIdle("q ← Euler changes nothing here")) return;
                syncQuatToEuler(scene_);
                history_.clear();
                scene_.lesson.sphereTrail.clear();
            },
            [&](const cmd::SetOrientationFromTool& c) {
                if (anglesIdle("typed numbers change nothing here")) return;
                const auto typed = fromTool(c.tool, c.variant, c.numbers);
                if (!typed) {
                    error(typed.error());
                    return;
                }
                // Both sides show the typed orientation: q exactly, the
                // sliders its angles read back (at the lock, the extraction's
                // own choice of α and γ), round-off below 1e-9° as 0 (a
                // slider would show "-0.0°"). A whole new orientation leaves
                // the set-up, as Reset both does.
                leaveSetUp();
                scene_.quatState = canonical(typed.value());
                const glm::dvec3 anglesRad = quatToEuler(scene_.sequence, scene_.quatState).anglesRad;
                for (int k = 0; k < 3; ++k) {
                    const double deg = radToDeg(anglesRad[k]);
                    scene_.eulerDeg[k] = std::abs(deg) < 1e-9 ? 0.0 : deg;
                }
                history_.clear();
                scene_.lesson.sphereTrail.clear();
            },
            [&](const cmd::ResetOrientation&) {
                if (anglesIdle("Reset both changes nothing here")) return;
                leaveSetUp();
                resetOrientation(scene_);
                history_.clear();
                scene_.lesson.sphereTrail.clear();
            },
            [&](const cmd::SetLesson& c) {
                // The kind is the tour step's: a command sets its parameters only.
                const LessonKind kind = scene_.lesson.kind;
                scene_.lesson = c.lesson;
                scene_.lesson.kind = kind;
            },
            [&](const cmd::Preset& c) { applyPreset(c.index); },
            [&](const cmd::NextPreset&) {
                const int n = static_cast<int>(presets().size());
                applyPreset(panel_.presetIndex < 0 ? 0 : (panel_.presetIndex + 1) % n);
            },
            [&](const cmd::PreviousPreset&) {
                const int n = static_cast<int>(presets().size());
                applyPreset(panel_.presetIndex < 0 ? n - 1 : (panel_.presetIndex + n - 1) % n);
            },
            [&](const cmd::ToggleTour&) {
                if (tourIndex_ >= 0) {
                    leaveTour();
                    note("Left the tour (T goes back to step " + std::to_string(lastTourIndex_ + 1) + ")");
                } else {
                    showTourStep(lastTourIndex_);
                }
            },
            // A clicker at either end stays there: a lecture does not wrap.
            [&](const cmd::NextStep&) {
                const int last = std::max(static_cast<int>(tourSteps().size()) - 1, 0);
                showTourStep(tourIndex_ >= 0 ? std::min(tourIndex_ + 1, last) : std::min(lastTourIndex_, last));
            },
            [&](const cmd::PreviousStep&) {
                const int last = std::max(static_cast<int>(tourSteps().size()) - 1, 0);
                showTourStep(tourIndex_ >= 0 ? std::max(tourIndex_ - 1, 0) : std::clamp(lastTourIndex_, 0, last));
            },
            [&](const cmd::TourStep& c) { showTourStep(c.index); },
            [&](const cmd::FollowPath& c) {
                if (c.on != scene_.path.enabled) leaveSetUp();
                followPath(scene_, c.on);
            },
            [&](const cmd::SetKeyframe& c) {
                leaveSetUp();
                (c.which == Keyframe::A ? scene_.path.keyADeg : scene_.path.keyBDeg) = c.deg;
            },
            [&](const cmd::CaptureKeyframe& c) {
                leaveSetUp();
                captureKeyframe(scene_, c.which);
            },
            [&](const cmd::SetPathT& c) { scene_.path.t = std::clamp(c.t, 0.0, 1.0); },
            [&](const cmd::PlayPath& c) {
                if (c.play && !scene_.path.enabled) leaveSetUp();
                if (c.play) followPath(scene_, true);
                scene_.path.playing = c.play;
            },
            [&](const cmd::SetPathLoop& c) { scene_.path.loop = c.loop; },
            [&](const cmd::SetPathSpeed& c) { scene_.path.speed = c.perSecond; },
            [&](const cmd::SetInterpolation& c) {
                if (c.interpolation != scene_.path.interpolation) leaveSetUp();
                scene_.path.interpolation = c.interpolation;
            },
            [&](const cmd::Open& c) {
                const std::string& path = c.path.empty() ? panel_.filePath : c.path;
                if (path.empty())
                    error("type a file name in the panel's File field first");
                else
                    openFile(path);
            },
            [&](const cmd::Drop& c) {
                for (const std::string& path : c.paths) openFile(path);
            },
            [&](const cmd::Save& c) {
                const std::string& path = c.path.empty() ? panel_.filePath : c.path;
                if (path.empty())
                    error("type a file name in the panel's File field first");
                else
                    saveScene(path);
            },
            [&](const cmd::Screenshot& c) { emit(effect::SaveScreenshot{c.path}); },
            [&](const cmd::SetCamera& c) {
                scene_.camera.yawDeg = c.yawDeg;
                scene_.camera.pitchDeg = c.pitchDeg;
                scene_.camera.distance = c.distance;
            },
            [&](const cmd::Orbit& c) { orbitCamera(scene_.camera, c.dx, c.dy); },
            [&](const cmd::Zoom& c) { zoomCamera(scene_.camera, c.steps); },
            [&](const cmd::ResetCamera&) { scene_.camera = homeCamera_; },
            [&](const cmd::Key& c) {
                const auto mapped = c.press.key >= 0 ? commandForKey(c.press.key, c.press.mods, false, touring())
                                                     : commandForChar(c.press.codepoint, false);
                if (mapped) execute(*mapped);
            },
            [&](const cmd::Wait&) {},  // the shell counts the frames
            [&](const cmd::TogglePanel&) { showPanel_ = !showPanel_; },
            [&](const cmd::ToggleCaption&) { showCaption_ = !showCaption_; },
            [&](const cmd::ToggleHelp&) { panel_.showHelp = !panel_.showHelp; },
            [&](const cmd::ToggleFullscreen&) { emit(effect::ToggleFullscreen{}); },
            [&](const cmd::DismissMessage&) { panel_.message.clear(); },
            [&](const cmd::Escape&) {
                if (panel_.showHelp)
                    panel_.showHelp = false;
                else if (!panel_.message.empty() && panel_.messageKind == MessageKind::Error)
                    panel_.message.clear();  // notes fade by themselves and never hold Escape up
                else
                    emit(effect::LeaveFullscreen{});
            },
            [&](const cmd::ScaleUi& c) {
                userScale_ = std::clamp(static_cast<float>(userScale_ * c.factor), kMinUiScale, kMaxUiScale);
            },
            [&](const cmd::SetPalette& c) { setPalette(c.palette); },
            [&](const cmd::NextPalette&) {
                const std::size_t n = kPaletteNames.size();
                std::size_t at = 0;
                while (at + 1 < n && kPaletteNames.entries[at].value != scene_.view.palette) ++at;
                setPalette(kPaletteNames.entries[(at + 1) % n].value);
            },
            [&](const cmd::Quit&) { emit(effect::Quit{}); },
        },
        command);
    // What the command's change asks to be worked out again, now rather
    // than while the next frame is drawn.
    refreshDerived(scene_);
}

void Lab::leaveSetUp() {
    // A title and caption describe the set-up a preset, a tour step or a
    // file came with: its sequence, its start and its path. The moves they
    // invite (the sliders, sync, body axes, the camera, t, a lesson's rows)
    // keep them; leaving the set-up (Reset both, another sequence or frame,
    // another path) would leave them describing what is no longer on screen.
    scene_.title.clear();
    scene_.caption.clear();
}

bool Lab::anglesIdle(const std::string& what) {
    // A number the views do not show must not change behind the lecturer's
    // back: the note says what drives this step instead.
    const std::string drivenBy = anglesDrivenBy(scene_);
    if (drivenBy.empty()) return false;
    note(what + ": " + drivenBy);
    return true;
}

void Lab::openFile(const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (ext == ".json")
        openScene(path);
    else if (ext == ".glb" || ext == ".gltf")
        openModel(path);
    else
        error(path + ": not a scene (.json) or a model (.glb, .gltf)");
}

void Lab::openScene(const std::string& path) {
    // Everything is loaded before anything is replaced, so a broken scene
    // or a broken model in it leaves the lab exactly as it was.
    auto loaded = readSceneFile(path);
    if (!loaded) {
        error(loaded.error());
        return;
    }
    const Scene& next = loaded.value().scene;
    auto shown = modelToShow("", path, next);
    if (!shown) {
        error(shown.error());
        return;
    }
    ModelSource source = shown.take();
    // A file is read again (it may have changed); a built-in model only
    // when another body is shown.
    std::optional<Model> model;
    if (source.isFile() || source != shown_) {
        auto body = loadSource(source);
        if (!body) {
            error(source.isFile() ? path + ": model: " + body.error() : body.error());
            return;
        }
        model = body.take();
    }
    scene_ = next;
    homeCamera_ = scene_.camera;
    source.path = absolute(source.path);
    own_ = source;
    if (model)
        showBody(source, std::move(*model));
    else
        scene_.model = sceneModelName(shown_);
    scenePath_ = path;
    panel_.filePath = path;
    panel_.presetIndex = -1;
    leaveTour();
    history_.clear();
    setTitle();
    const auto& warnings = loaded.value().warnings;
    for (const std::string& warning : warnings) emit(effect::PrintLine{"warning: " + warning});
    note(warnings.empty()
             ? "Opened " + path
             : "Opened " + path + " with " + std::to_string(warnings.size()) + " warning(s): " + warnings.front());
}

void Lab::openModel(const std::string& path) {
    auto model = loadModel(path);
    if (!model) {
        error(model.error());
        return;
    }
    std::string text = "Showing " + path + " (" + std::to_string(model.value().triangleCount()) + " triangles)";
    for (const std::string& warning : model.value().warnings) emit(effect::PrintLine{"warning: " + warning});
    if (!model.value().warnings.empty()) text += "; " + model.value().warnings.front();
    own_ = ModelSource{absolute(path), BuiltinModel::Sword};
    showBody(own_, model.take());
    note(text);
}

void Lab::applyPreset(int index) {
    auto preset = loadPreset(static_cast<std::size_t>(std::max(index, 0)));
    if (index < 0 || !preset) {
        error(preset.ok() ? "there is no preset " + std::to_string(index + 1) : preset.error());
        return;
    }
    // A preset sets the orientation, sequence and camera; the palette
    // chosen for the audience stays, and so does the model the lecturer
    // dropped, unless the preset names a built-in model of its own (showSetUpBody).
    const Palette palette = scene_.view.palette;
    scene_ = preset.value();
    scene_.view.palette = palette;
    showSetUpBody();
    homeCamera_ = scene_.camera;
    panel_.presetIndex = index;
    leaveTour();  // PageDown / PageUp step through the presets again
    history_.clear();
}

void Lab::showTourStep(int index) {
    auto step = loadTourStep(static_cast<std::size_t>(std::max(index, 0)));
    if (index < 0 || !step) {
        error(step.ok() ? "there is no tour step " + std::to_string(index + 1) : step.error());
        return;
    }
    // As a preset: the palette stays, and the model the lecturer dropped
    // unless the step names a built-in model.
    const Palette palette = scene_.view.palette;
    scene_ = step.value();
    scene_.view.palette = palette;
    showSetUpBody();
    homeCamera_ = scene_.camera;
    panel_.presetIndex = -1;
    tourIndex_ = index;
    lastTourIndex_ = index;
    history_.clear();
}

Result<Model> Lab::loadSource(const ModelSource& source) {
    return source.isFile() ? loadModel(source.path) : loadBuiltinModel(builtinModelFile(source.builtin));
}

void Lab::showBody(const ModelSource& source, Model model) {
    emit(effect::ShowModel{std::move(model), source.isFile()});
    shown_ = source;
    scene_.model = sceneModelName(shown_);
}

void Lab::showSetUpBody() {
    // Presets and tour steps are embedded, so they can only name a built-in
    // model: that one is shown (the aerospace preset's aircraft). One that
    // names none shows the lecturer's own body again: the one dropped,
    // opened or given on the command line, else the sword.
    const auto builtin = builtinModelNamed(scene_.model);
    const ModelSource wanted = !scene_.model.empty() && builtin ? ModelSource{"", *builtin} : own_;
    if (wanted != shown_) {
        auto body = loadSource(wanted);
        if (body) {
            showBody(wanted, body.take());
            return;
        }
        error(body.error());
    }
    scene_.model = sceneModelName(shown_);
}

void Lab::setPalette(Palette palette) {
    if (palette == scene_.view.palette) return;
    scene_.view.palette = palette;
    note(std::string("Palette: ") + paletteLabel(palette) + " (V changes it)");
}

void Lab::leaveTour() {
    if (tourIndex_ >= 0) lastTourIndex_ = tourIndex_;
    tourIndex_ = -1;
}

void Lab::saveScene(const std::string& path) {
    Scene out = scene_;
    out.model = sceneModelName(shown_);  // "" or a built-in model's name
    std::string without;
    if (shown_.isFile()) {
        // Relative to the saved file's folder, as the format reads it; a
        // scene may only name a model in its own folder or below
        // (io/paths.h), so one elsewhere is left out, and the note says so.
        std::error_code ec;
        const fs::path folder = fs::absolute(path, ec).parent_path();
        const fs::path relative = fs::relative(shown_.path, folder, ec);
        out.model.clear();
        if (!ec && !relative.empty() && relativePathProblem(relative.string()).empty())
            // A file named like a built-in model is named through its folder.
            out.model = (builtinModelNamed(relative.string()) ? "./" : "") + relative.string();
        else
            without = " (without the model: " + shown_.path + " is not in the scene's folder)";
    }
    auto written = writeSceneFile(out, path);
    if (!written) {
        error(written.error());
        return;
    }
    scenePath_ = path;
    setTitle();
    note("Saved " + path + without);
}

}  // namespace gimbal
