// lab.h — the lab core of gimbal-lab: its state and everything it does,
// without a window. The shell (app.cpp) owns the window, the GL context and
// the loop; it hands every command here (keys, the panel, scripts, dropped
// files) and carries out what comes back as effects: show a model, save a
// screenshot, fullscreen, the title, quit, a line for stderr.
//
// Tests drive the lab directly (tests/app/test_lab.cpp): a slider edit, a
// key, a script line and a panel button that mean the same thing give the
// same Scene. Nothing here includes GLFW, GL or ImGui.
#pragma once

#include "assets/model.h"
#include "core/result.h"
#include "io/files.h"
#include "lab/commands.h"
#include "scene/scene.h"
#include "scene/scene_edit.h"
#include "scene/scene_json.h"
#include "ui/control_panel.h"

#include <string>
#include <variant>
#include <vector>

namespace gimbal {

// The window's title, and the start of it when a scene is open.
inline constexpr const char* kLabTitle = "Gimbal Lab";

namespace effect {

struct ShowModel {
    Model model;
    bool fit = true;
};  // fit: scale it to the rings (not the built-in sword)
struct SaveScreenshot {
    std::string path;
};  // "" for gimbal-lab-<time>.png in the current folder
struct ToggleFullscreen {};
struct LeaveFullscreen {};
struct SetTitle {
    std::string title;
};
struct Quit {};
struct PrintLine {
    std::string line;
};  // for stderr, without the program's name

}  // namespace effect

using Effect = std::variant<effect::ShowModel, effect::SaveScreenshot, effect::ToggleFullscreen,
                            effect::LeaveFullscreen, effect::SetTitle, effect::Quit, effect::PrintLine>;

class Lab {
public:
    Lab();

    // The scene and model to start with ("" for none: the built-in scene and
    // sword). Loads everything before anything changes; the model comes back
    // as a ShowModel effect. A one-line error names the file.
    Result<bool> start(const std::string& scenePath, const std::string& modelPath);

    // The scene started with is tour step `index` (from 0) as a lecturer
    // left it (the web page's link: the step's scene, moved): the badge
    // shows the step, and PageDown and PageUp go on from it. False, with
    // nothing changed, for an index out of range.
    bool resumeTourAt(int index);

    // Carries the command out now; what it asks of the shell is queued.
    void execute(const Command& command);
    std::vector<Effect> takeEffects();

    // Time passing, in seconds: `playSeconds` moves a playing path or
    // composition lesson (advancePlay; the shell caps it, so a stall does not make playback leap); `wallSeconds`,
    // the time that really passed, runs the timers down: notes fade, the jump
    // highlight ends. Returns true when a timer ran out (the picture changes).
    bool advance(double playSeconds, double wallSeconds);
    // Adds the quaternion side's orientation to the history, flagging a jump.
    void recordHistory();

    Scene& scene() { return scene_; }
    const Scene& scene() const { return scene_; }
    PanelState& panel() { return panel_; }
    const PanelState& panel() const { return panel_; }
    const AngleHistory& history() const { return history_; }
    int tourIndex() const { return tourIndex_; }  // from 0; −1 outside the tour
    bool touring() const { return tourIndex_ >= 0; }
    bool panelShown() const { return showPanel_; }
    bool captionShown() const { return showCaption_; }
    float userScale() const { return userScale_; }  // --ui-scale, then Ctrl+= and Ctrl+−
    void setUserScale(float scale) { userScale_ = scale; }
    const std::string& modelPath() const { return shown_.path; }  // absolute; "" for a built-in model
    const ModelSource& modelShown() const { return shown_; }
    const std::string& scenePath() const { return scenePath_; }
    // The files the lab read, which no screenshot or dump may replace.
    std::vector<FileIdentity> inputFiles() const;

    void note(const std::string& text);
    void error(const std::string& text);

private:
    // The title and caption stop applying: the lecturer left the set-up
    // they describe.
    void leaveSetUp();
    // True, with a note beginning with `what`, where α, β, γ and the
    // quaternion side do not act (anglesDrivenBy).
    bool anglesIdle(const std::string& what);
    void openFile(const std::string& path);
    void openScene(const std::string& path);
    void openModel(const std::string& path);
    void saveScene(const std::string& path);
    void applyPreset(int index);
    Result<Model> loadSource(const ModelSource& source);
    // Shows `model`, loaded from `source`, in both views.
    void showBody(const ModelSource& source, Model model);
    // The body of the preset or tour step just set up (scene_.model).
    void showSetUpBody();
    void showTourStep(int index);
    void leaveTour();
    void setPalette(Palette palette);
    void setTitle();
    void emit(Effect effect) { effects_.push_back(std::move(effect)); }

    Scene scene_;
    Camera homeCamera_;  // what C and Home go back to: the camera the scene came with
    ModelSource shown_;  // what the views show; scene_.model names it (sceneModelName)
    ModelSource own_;  // the lecturer's body: the command line's, an opened scene's or a dropped one
    std::string scenePath_;  // the scene file last opened or saved, for the title
    PanelState panel_;
    AngleHistory history_;
    bool showPanel_ = true;
    bool showCaption_ = true;  // H: a caption that no longer fits the moved sliders can be hidden
    float userScale_ = 1.0f;
    int tourIndex_ = -1;
    int lastTourIndex_ = 0;  // where T takes the tour back to
    std::vector<Effect> effects_;
};

}  // namespace gimbal
