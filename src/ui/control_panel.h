// control_panel.h — the interactive panel of gimbal-lab: everything the
// lecturer touches and reads under the two views.
//
// Features:
// - sliders α, β, γ in degrees (drag, or ctrl+click to type a value), each
//   labelled with its axis letter in the axis colour;
// - the sequence (12 sequences × intrinsic/extrinsic = all 24), the axes the
//   quaternion side turns about (world or body), "quaternion ← Euler" and
//   "reset both";
// - presets, and a file field with Open and Save;
// - a minimal path section (follow the path, t, play) for scenes that have one;
// - live readouts for both views: matrix, quaternion (w, x, y, z), axis-angle,
//   rotation vector, and the Euler angles re-extracted in the chosen sequence
//   with the lock flag;
// - the quaternion side's orientation as ten other tools write it, and a
//   row to type one tool's numbers (ui/tools_panel.h);
// - the quaternion side's extracted angles over its last movements as a
//   plot, with jumps (see AngleHistory in scene/scene_edit.h) marked there and
//   highlighted in the readout;
// - a message banner (errors stay until dismissed, notes fade), and the help
//   overlay listing every shortcut (the app's key handling follows shortcuts()).
//
// The panel changes nothing itself: every widget sends a command
// (lab/commands.h), the same a key or a script line sends, and the lab core
// (app/lab.h) carries it out at once. Everything is sized by the UI scale.
// Call between ImGui::NewFrame() and ImGui::Render(); no GL here.
#pragma once

#include "core/name_table.h"
#include "scene/frame.h"
#include "lab/commands.h"
#include "scene/scene_edit.h"
#include "ui/tools_panel.h"
#include "ui/ui_context.h"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace gimbal {

struct Shortcut {
    const char* keys;
    const char* action;
};
// Every keyboard and mouse shortcut of the window, in the order the help
// overlay lists them (and docs/window.md repeats them).
const std::vector<Shortcut>& shortcuts();

// A palette as the window names it to the audience ("colour-blind safe").
const char* paletteLabel(Palette palette);

// How long the jump highlight stays after the last jump, and how long a note
// (not an error) stays on screen.
inline constexpr double kJumpHighlightSeconds = 2.5;
inline constexpr double kNoteSeconds = 4.0;

enum class MessageKind { Note, Error };

// The rows of widgets the panel's controls column holds: α, β, γ, the
// sequence and the axes the quaternion side turns about. The picture
// makes the panel this tall (picture.cpp).
inline constexpr int kPanelRows = 5;

// The panel's right cell: the Scene's rows, both sides' numbers, the
// history plot (the path's controls while a path is followed), or the
// quaternion side as other tools write it (ui/tools_panel.h).
enum class SideTab { Scene, Numbers, Plot, Tools };
// As gimbal-render --ui-tab names them ("plot": History, Path or the lesson's plot).
inline constexpr NameTable<SideTab, 4> kSideTabNames{{{
    {SideTab::Scene, "scene"},
    {SideTab::Numbers, "numbers"},
    {SideTab::Plot, "plot"},
    {SideTab::Tools, "tools"},
}}};

// What the panel keeps between frames; owned by the app.
struct PanelState {
    std::string filePath;  // the Open/Save field
    // The web page: Open asks the browser for files (a picker) and Save
    // downloads under the field's name, so the field names no folder.
    bool browserFiles = false;
    std::vector<std::string> presetNames;
    int presetIndex = -1;  // the preset last loaded, −1 for none
    bool showHelp = false;
    SideTab sideTab = SideTab::Scene;
    bool followingShown = false;  // the panel last showed a followed path (its Path tab opens when one starts)
    LessonKind lessonPlotShown =
        LessonKind::None;  // the lesson whose plot tab was last open (one that starts opens it)
    ToolsTabState tools;  // the Tools tab's typing row and page
    double jumpHighlightSeconds = 0.0;  // > 0 while the jump highlight shows
    std::string message;  // shown in the banner while not empty
    MessageKind messageKind = MessageKind::Note;
    double messageSeconds = 0.0;  // notes: time left; errors stay until dismissed
};

// What was drawn, for the scripted tests: they cannot see pixels, but they can
// check that the error banner and the jump highlight were on screen.
struct PanelDrawn {
    bool messageBanner = false;
    bool errorBanner = false;
    bool jumpHighlight = false;
    bool help = false;
    bool angleSliders = false;  // α, β, γ were shown
    bool angleSlidersTakeEdits = false;  // ...and could be moved
    bool lessonPlot = false;  // the lesson's plot was drawn in its tab
    glm::dvec3 angleSlidersDeg{0.0};  // the values they showed
    ToolsTabDrawn tools;  // the Tools tab, when open
    // Where the α, β, γ sliders and the File field were drawn, as (x0, y0,
    // x1, y1) in framebuffer pixels (zero when not drawn): the window tests
    // click them wherever the layout puts them.
    std::array<glm::vec4, 3> angleSliderRects{};
    glm::vec4 fileFieldRect{0.0f};
};

// What drives the views where α, β, γ (the sliders, Q/A, W/S, E/D and the
// script's set and move) do not act: a lesson's own controls (its views
// never follow the angles) or the path while it is followed. "" where they
// turn the swords. The panel shows it in place of the sliders' effect, the
// lab core as the note of a key that did nothing.
std::string anglesDrivenBy(const Scene& scene);

// The q readout of a matrix that is not a rotation (a drifted or LERPed
// one): its ‖RᵀR − I‖, written as the views write it.
std::string notARotationReadout(const glm::dmat3& matrix);

// Describes the Scene as it is now (scene/frame.h), at most once a frame:
// the panel asks for it after its controls have edited the Scene, so its
// readouts show what this frame draws.
using FrameSource = std::function<const FrameDescription&()>;

struct PanelInputs {
    const FrameLayout* layout = nullptr;
    FrameSource describe;
    const UiFonts* fonts = nullptr;
    float uiScale = 1.0f;
    const AngleHistory* history = nullptr;  // the quaternion side's extracted angles
    // What the lecturer asks for (lab/commands.h), carried out at once.
    CommandSink act = [](const Command&) {};
    // Called after the controls, before the readouts and the plot: the lab
    // records the movement (and any jump) the controls just made.
    std::function<void()> afterControls;
};

// Draws the panel (in layout.panel, when it has a size), the message banner
// and the help overlay. Every change goes through inputs.act, which edits
// `scene` at once; nothing is sent after the Scene is described
// (inputs.describe). `state`: only the File field is typed into.
PanelDrawn drawControlPanel(const Scene& scene, PanelState& state, const PanelInputs& inputs);

// Puts a message in the banner: errors stay until dismissed, notes fade.
void showMessage(PanelState& state, MessageKind kind, std::string text);

// Counts the panel's timers down by `seconds`; true while any of them still
// needs frames (so the app keeps drawing until they run out).
bool advancePanelTimers(PanelState& state, double seconds);

}  // namespace gimbal
