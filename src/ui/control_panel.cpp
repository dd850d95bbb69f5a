#include "ui/control_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include "core/angles.h"
#include "core/axis_angle.h"
#include "core/matrix.h"
#include "io/messages.h"
#include "ui/im_color.h"
#include "ui/lesson_draw.h"
#include "ui/lesson_view.h"
#include "ui/path_panel.h"

namespace gimbal {

namespace {

// Largest value a typed slider entry may take: the scene format's bound, so
// whatever the panel accepts can be saved and read back.
constexpr double kMaxTypedDeg = 1e6;
// The plot's x step is the box width over at least this many samples.
constexpr std::size_t kPlotMinSlots = 24;

// α, β, γ in the history plot: three hues that differ for every viewer and
// do not claim an axis (proper sequences use one axis letter twice).
const ImU32 kPlotColors[3] = {IM_COL32(255, 196, 70, 255), IM_COL32(90, 220, 255, 255), IM_COL32(255, 110, 200, 255)};

// Rounds −0 and print noise to 0, so readouts never show "-0.0000".
double clean(double v) { return std::abs(v) < 5e-5 ? 0.0 : v; }

void heading(const UiFonts& fonts, const char* text, const ImVec4& color) {
    ImGui::PushFont(fonts.heading);
    ImGui::TextColored(color, "%s", text);
    ImGui::PopFont();
}

// The last item's rectangle, for PanelDrawn.
glm::vec4 itemRect() {
    const ImVec2 min = ImGui::GetItemRectMin();
    const ImVec2 max = ImGui::GetItemRectMax();
    return {min.x, min.y, max.x, max.y};
}

// One label column wide enough for the longest label, so the widgets line up.
void rowLabel(const char* text, float labelWidth) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(text);
    ImGui::SameLine(labelWidth);
}

using draw::roomForRow;

void sliders(const Scene& scene, float s, const CommandSink& act, PanelDrawn& drawn) {
    const std::string drivenBy = anglesDrivenBy(scene);
    if (lessonOwnsViews(scene)) {
        // A lesson's views never follow α, β, γ: one line in their place
        // says which of the rows above does.
        const std::string line = std::string(angleName(scene, 0)) + ", " + angleName(scene, 1) + ", " +
                                 angleName(scene, 2) + ": " + drivenBy;
        if (roomForRow() && ImGui::CalcTextSize(line.c_str()).x <= ImGui::GetContentRegionAvail().x)
            ImGui::TextColored(ink().panelDim, "%s", line.c_str());
        return;
    }
    // Along a path the sliders show the angles the left view shows, and
    // wait: the path has the views until it is turned off.
    const glm::dvec3 shown = currentEulerDeg(scene);
    const bool takeEdits = drivenBy.empty();
    drawn.angleSliders = true;
    drawn.angleSlidersTakeEdits = takeEdits;
    drawn.angleSlidersDeg = shown;
    // The swatch after the names: in α's column, or half a letter's height
    // past the widest aerospace name, from where the row starts.
    const bool named = aerospaceNamed(scene.sequence, scene.angleNames);
    float namesWidth = 0.0f;
    for (int i = 0; i < kSliderCount; ++i)
        namesWidth = std::max(namesWidth, ImGui::CalcTextSize(angleName(scene, i)).x);
    const float swatchFromRow = namesWidth + 0.5f * ImGui::GetFontSize();
    // To `x` past the row's start (named) or α's column, on this line.
    const auto column = [&](float rowX, float x, float greekColumn) {
        ImGui::SameLine(named ? 0.0f : greekColumn);
        if (named) ImGui::SetCursorScreenPos(ImVec2(rowX + x, ImGui::GetCursorScreenPos().y));
    };
    if (!takeEdits) ImGui::BeginDisabled();
    for (int i = 0; i < kSliderCount && roomForRow(); ++i) {
        ImGui::PushID(i);
        const Axis axis = scene.sequence.axis(i);
        const float rowX = ImGui::GetCursorScreenPos().x;
        ImGui::AlignTextToFramePadding();
        ImGui::TextUnformatted(angleName(scene, i));
        column(rowX, swatchFromRow, 20.0f * s);
        // A swatch in the colour of the ring this slider turns
        // (scene/palette.h), then its axis letter in the text's own colour:
        // ring colours are marks, too faint for text on the panel.
        const ImVec2 at = ImGui::GetCursorScreenPos();
        const float side = 0.55f * ImGui::GetFontSize();
        const float top = at.y + 0.5f * (ImGui::GetFrameHeight() - side);
        ImGui::GetWindowDrawList()->AddRectFilled(
            ImVec2(at.x, top), ImVec2(at.x + side, top + side),
            imColor(paletteColors(scene.view.palette).rings[static_cast<std::size_t>(i)]), 0.2f * side);
        ImGui::Dummy(ImVec2(side, ImGui::GetFrameHeight()));
        ImGui::SameLine(0.0f, 0.25f * side);
        ImGui::Text("%c", axisLetter(axis));
        column(rowX, swatchFromRow + 30.0f * s, 50.0f * s);
        ImGui::SetNextItemWidth(-FLT_MIN);
        const SliderRange range = sliderRange(scene.sequence, i);
        double value = shown[i];
        // No AlwaysClamp: a typed 270° stays 270°, as the scene format keeps it.
        if (ImGui::SliderScalar("##angle", ImGuiDataType_Double, &value, &range.minDeg, &range.maxDeg, "%.1f°")) {
            if (std::isfinite(value)) act(cmd::SetSlider{i, std::clamp(value, -kMaxTypedDeg, kMaxTypedDeg)});
        }
        drawn.angleSliderRects[static_cast<std::size_t>(i)] = itemRect();
        ImGui::PopID();
    }
    if (!takeEdits) {
        ImGui::EndDisabled();
        // One line under the sliders, where it fits (the greyed sliders say it too).
        if (roomForRow() && ImGui::CalcTextSize(drivenBy.c_str()).x <= ImGui::GetContentRegionAvail().x)
            ImGui::TextColored(ink().panelDim, "%s", drivenBy.c_str());
    }
}

void sequenceRow(const Scene& scene, float s, float labelWidth, const CommandSink& act) {
    rowLabel("Sequence", labelWidth);
    const EulerFrame frame = scene.sequence.frame();
    const std::string letters =
        EulerSeq(scene.sequence.axis(0), scene.sequence.axis(1), scene.sequence.axis(2), EulerFrame::Intrinsic).name();
    ImGui::SetNextItemWidth(76.0f * s);
    if (ImGui::BeginCombo("##sequence", letters.c_str())) {
        // The 12 intrinsic entries of all() give the letters; the radio
        // buttons give the frame, so all 24 conventions are reachable.
        for (int i = 0; i < 12; ++i) {
            const EulerSeq& seq = EulerSeq::all()[static_cast<std::size_t>(i)];
            if (i == 6) ImGui::Separator();
            const bool selected = seq.name() == letters;
            if (ImGui::Selectable(seq.name().c_str(), selected) && !selected)
                act(cmd::SetSequence{EulerSeq(seq.axis(0), seq.axis(1), seq.axis(2), frame)});
            if (selected) ImGui::SetItemDefaultFocus();
        }
        ImGui::EndCombo();
    }
    const auto choose = [&](EulerFrame option) {
        act(cmd::SetSequence{EulerSeq(scene.sequence.axis(0), scene.sequence.axis(1), scene.sequence.axis(2), option)});
    };
    if (const auto first =
            draw::twoChoices(kEulerFrameNames.nameOf(EulerFrame::Intrinsic),
                             kEulerFrameNames.nameOf(EulerFrame::Extrinsic), frame == EulerFrame::Intrinsic)) {
        const EulerFrame option = *first ? EulerFrame::Intrinsic : EulerFrame::Extrinsic;
        if (option != frame) choose(option);
    }
}

void quaternionAxesRow(const Scene& scene, float labelWidth, const CommandSink& act) {
    rowLabel("q turns", labelWidth);
    if (const auto first = draw::twoChoices("world axes", "body axes", scene.sliderAxes == SliderAxes::World)) {
        const SliderAxes axes = *first ? SliderAxes::World : SliderAxes::Body;
        if (axes != scene.sliderAxes) act(cmd::SetSliderAxes{axes});
    }
}

void quaternionButtons(float labelWidth, const CommandSink& act) {
    rowLabel("Both", labelWidth);
    if (ImGui::Button("q ← Euler")) act(cmd::SyncQuatToEuler{});
    ImGui::SameLine();
    if (ImGui::Button("Reset both")) act(cmd::ResetOrientation{});
}

void presetRow(const PanelState& state, float labelWidth, const CommandSink& act) {
    rowLabel("Preset", labelWidth);
    ImGui::SetNextItemWidth(-FLT_MIN);
    const bool known = state.presetIndex >= 0 && state.presetIndex < static_cast<int>(state.presetNames.size());
    const std::string current = known ? state.presetNames[static_cast<std::size_t>(state.presetIndex)] : "choose…";
    if (ImGui::BeginCombo("##preset", current.c_str(), ImGuiComboFlags_HeightLargest)) {
        for (std::size_t i = 0; i < state.presetNames.size(); ++i) {
            char label[256];
            if (i < 9)
                std::snprintf(label, sizeof label, "%zu  %s", i + 1, state.presetNames[i].c_str());
            else
                std::snprintf(label, sizeof label, "    %s", state.presetNames[i].c_str());
            if (ImGui::Selectable(label, static_cast<int>(i) == state.presetIndex))
                act(cmd::Preset{static_cast<int>(i)});
        }
        ImGui::EndCombo();
    }
}

void fileRow(PanelState& state, float labelWidth, const CommandSink& act, PanelDrawn& drawn) {
    rowLabel("File", labelWidth);
    const ImGuiStyle& style = ImGui::GetStyle();
    const char* openLabel = state.browserFiles ? "Open…" : "Open";
    const float buttons = ImGui::CalcTextSize(openLabel).x + ImGui::CalcTextSize("Save").x +
                          4.0f * style.FramePadding.x + 2.0f * style.ItemSpacing.x;
    ImGui::SetNextItemWidth(std::max(40.0f, ImGui::GetContentRegionAvail().x - buttons));
    const bool entered =
        ImGui::InputTextWithHint("##file", "scene.json", &state.filePath, ImGuiInputTextFlags_EnterReturnsTrue);
    drawn.fileFieldRect = itemRect();
    ImGui::SameLine();
    if (state.browserFiles) {
        // The page opens its picker for an Open without a file, and names
        // the download after the field (scene.json when it is empty).
        if (ImGui::Button(openLabel)) act(cmd::Open{});
        ImGui::SameLine();
        if (ImGui::Button("Save")) act(cmd::Save{state.filePath});
        return;
    }
    if ((ImGui::Button(openLabel) || entered) && !state.filePath.empty()) act(cmd::Open{state.filePath});
    ImGui::SameLine();
    if (ImGui::Button("Save") && !state.filePath.empty()) act(cmd::Save{state.filePath});
}

// Following the path puts its controls where the history plot was.
void pathRow(const Scene& scene, float labelWidth, const CommandSink& act) {
    rowLabel("Path", labelWidth);
    bool on = scene.path.enabled;
    if (ImGui::Checkbox("follow A → B", &on)) act(cmd::FollowPath{on});
}

float labelWidthFor(float s) { return 84.0f * s; }

// The controls column: what the lecturer reaches for all the time.
void controls(const Scene& scene, float s, const CommandSink& act, PanelDrawn& drawn) {
    const float labelWidth = labelWidthFor(s);
    drawLessonControls(scene, s, labelWidth, act);  // a tour step's own controls first
    sliders(scene, s, act, drawn);
    if (roomForRow()) sequenceRow(scene, s, labelWidth, act);
    if (roomForRow()) quaternionAxesRow(scene, labelWidth, act);
}

// The Scene tab: both sides at once, presets, files and the path.
void sceneRows(const Scene& scene, PanelState& state, float s, const CommandSink& act, PanelDrawn& drawn) {
    const float labelWidth = labelWidthFor(s);
    if (roomForRow()) quaternionButtons(labelWidth, act);
    if (roomForRow()) presetRow(state, labelWidth, act);
    if (roomForRow()) fileRow(state, labelWidth, act, drawn);
    if (roomForRow()) pathRow(scene, labelWidth, act);
}

// What the readouts of the quaternion view should stress.
struct ReadoutMarks {
    bool jump = false;
    double jumpStepDeg = 0.0;
    double jumpTurnDeg = 0.0;
};

// The width of one view's column of values: its widest line in the mono font.
float readoutValueWidth(const UiFonts& fonts) {
    ImGui::PushFont(fonts.mono);
    const float width = ImGui::CalcTextSize("(-0.000, -0.000, -0.000, -0.000)").x;
    ImGui::PopFont();
    return width;
}

float readoutLabelWidth(const UiFonts& fonts) {
    ImGui::PushFont(fonts.mono);
    const float width = ImGui::CalcTextSize("axis θ").x;
    ImGui::PopFont();
    return width;
}

// Behind a jump's numbers: a red dark enough for white text at 7:1.
constexpr ImU32 kJumpFill = IM_COL32(150, 30, 22, 255);

// A filled box behind the next line of text, so a jump is seen from the back row.
void highlightNextLine(const char* text) {
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const ImVec2 size = ImGui::CalcTextSize(text);
    const float pad = 2.0f * ImGui::GetStyle().FramePadding.y;
    ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(at.x - pad, at.y - 0.5f * pad),
                                              ImVec2(at.x + size.x + pad, at.y + size.y + 0.5f * pad), kJumpFill, 3.0f);
}

// Both views' rotations side by side: matrix, quaternion, axis-angle,
// rotation vector and the Euler angles extracted in the scene's sequence.
// Returns true when the jump highlight was drawn.
bool readouts(const Scene& scene, const FrameDescription& frame, const UiFonts& fonts, const ReadoutMarks& marks) {
    const RotationForms* const views[2] = {&frame.euler.forms, &frame.quat.forms};
    const float valueWidth = readoutValueWidth(fonts);
    if (!ImGui::BeginTable("##readouts", 3, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_NoPadOuterX)) return false;
    bool highlighted = false;
    ImGui::TableSetupColumn("##what", ImGuiTableColumnFlags_WidthFixed, readoutLabelWidth(fonts));
    ImGui::TableSetupColumn("##left", ImGuiTableColumnFlags_WidthFixed, valueWidth);
    ImGui::TableSetupColumn("##right", ImGuiTableColumnFlags_WidthFixed, valueWidth);

    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(1);
    heading(fonts, "Euler (left)", ImVec4(0.93f, 0.94f, 0.96f, 1.0f));
    ImGui::TableSetColumnIndex(2);
    heading(fonts, "Quaternion (right)", ImVec4(0.93f, 0.94f, 0.96f, 1.0f));

    ImGui::PushFont(fonts.mono);
    const auto row = [](const char* label) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextColored(ink().panelDim, "%s", label);
    };
    row("R");
    for (int v = 0; v < 2; ++v) {
        ImGui::TableSetColumnIndex(v + 1);
        const glm::dmat3& m = views[v]->matrix;
        for (int r = 0; r < 3; ++r) ImGui::Text("|%8.4f%8.4f%8.4f |", clean(m[0][r]), clean(m[1][r]), clean(m[2][r]));
    }
    char line[160];
    row("q");
    for (int v = 0; v < 2; ++v) {
        ImGui::TableSetColumnIndex(v + 1);
        const Quat& q = views[v]->q;
        if (views[v]->isRotation)
            ImGui::Text("(%.3f, %.3f, %.3f, %.3f)", clean(q.w), clean(q.x), clean(q.y), clean(q.z));
        else
            ImGui::TextColored(ink().lockText, "%s", notARotationReadout(views[v]->matrix).c_str());
    }
    row("axis θ");
    for (int v = 0; v < 2; ++v) {
        if (!views[v]->isRotation) continue;
        ImGui::TableSetColumnIndex(v + 1);
        const AxisAngle& aa = views[v]->axisAngle;
        ImGui::Text("(%.3f, %.3f, %.3f) %.2f°", clean(aa.axis.x), clean(aa.axis.y), clean(aa.axis.z),
                    clean(radToDeg(aa.angleRad)));
    }
    row("r rad");
    for (int v = 0; v < 2; ++v) {
        if (!views[v]->isRotation) continue;
        ImGui::TableSetColumnIndex(v + 1);
        const glm::dvec3& rv = views[v]->rotationVector;
        ImGui::Text("(%.4f, %.4f, %.4f)", clean(rv.x), clean(rv.y), clean(rv.z));
    }
    // The angles read back: one row "XYZ (α°, β°, γ°)", or with names one
    // row per angle, "yaw  30.0°".
    const bool named = aerospaceNamed(scene.sequence, scene.angleNames);
    for (int angle = 0; angle < (named ? 3 : 1); ++angle) {
        row(named ? angleName(scene, angle) : scene.sequence.name().c_str());
        for (int v = 0; v < 2; ++v) {
            if (!views[v]->isRotation) continue;
            ImGui::TableSetColumnIndex(v + 1);
            const EulerAngles& e = views[v]->euler;
            if (named)
                std::snprintf(line, sizeof line, "%.1f°", clean(radToDeg(e.anglesRad[angle])));
            else
                std::snprintf(line, sizeof line, "(%.1f°, %.1f°, %.1f°)", clean(radToDeg(e.anglesRad.x)),
                              clean(radToDeg(e.anglesRad.y)), clean(radToDeg(e.anglesRad.z)));
            const bool jump = v == 1 && marks.jump;
            if (jump) {
                highlightNextLine(line);
                highlighted = true;
                ImGui::TextColored(ImVec4(1, 1, 1, 1), "%s", line);
            } else {
                ImGui::TextUnformatted(line);
            }
            if (e.gimbalLock && angle == 0) {
                ImGui::SameLine();
                ImGui::TextColored(ink().lockText, "lock");
            }
        }
    }
    ImGui::PopFont();
    if (marks.jump) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(2);
        ImGui::TextColored(ink().jumpText, "↯ jumped %.0f°, turned %.1f°", marks.jumpStepDeg, marks.jumpTurnDeg);
    }
    ImGui::EndTable();
    return highlighted;
}

// The three extracted angles of the quaternion side, oldest on the left.
void historyPlot(const Scene& scene, const AngleHistory& history, const UiFonts& fonts, float s) {
    char title[96];
    std::snprintf(title, sizeof title, "Right %s in %s", bodyName(scene), scene.sequence.name().c_str());
    if (!roomForRow()) return;
    heading(fonts, title, ImVec4(0.93f, 0.94f, 0.96f, 1.0f));
    if (!roomForRow()) return;
    for (int i = 0; i < 3; ++i) {
        if (i > 0) ImGui::SameLine();
        ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kPlotColors[i]), "— %s", angleName(scene, i));
    }
    ImGui::SameLine();
    ImGui::TextColored(ink().jumpText, "  | jump");

    const ImVec2 topLeft = ImGui::GetCursorScreenPos();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float lineHeight = ImGui::GetTextLineHeightWithSpacing();
    // Fill the cell, leaving one line for the scale, but never below a size
    // at which the lines still read.
    const ImVec2 size(avail.x, avail.y - lineHeight - 2.0f * ImGui::GetStyle().ItemSpacing.y);
    if (size.x < 40.0f * s || size.y < 0.5f * lineHeight) return;
    ImGui::Dummy(size);
    ImDrawList* list = ImGui::GetWindowDrawList();
    const ImVec2 bottomRight(topLeft.x + size.x, topLeft.y + size.y);
    list->AddRectFilled(topLeft, bottomRight, IM_COL32(255, 255, 255, 16), 3.0f * s);
    // Angles span (−180°, 180°]; grid lines at −90°, 0°, 90°.
    const auto yOf = [&](double deg) { return topLeft.y + static_cast<float>((180.0 - deg) / 360.0) * size.y; };
    for (double grid : {-90.0, 0.0, 90.0})
        list->AddLine(ImVec2(topLeft.x, yOf(grid)), ImVec2(bottomRight.x, yOf(grid)),
                      grid == 0.0 ? IM_COL32(255, 255, 255, 60) : IM_COL32(255, 255, 255, 28), 1.0f);
    ImGui::PushFont(fonts.mono);
    ImGui::TextColored(ink().panelDim, "±180° · %zu %s", history.size(),
                       history.size() == 1 ? "movement" : "movements");
    ImGui::PopFont();

    const std::size_t n = history.size();
    if (n == 0) return;
    // A few movements spread over the box; a long history fills it.
    const float dx = size.x / static_cast<float>(std::max<std::size_t>(n, kPlotMinSlots) - 1);
    // The newest sample sits at the right edge.
    const auto xOf = [&](std::size_t index) { return bottomRight.x - static_cast<float>(n - 1 - index) * dx; };
    for (std::size_t k = 1; k < n; ++k) {
        if (history.at(k).jump)
            list->AddLine(ImVec2(xOf(k), topLeft.y), ImVec2(xOf(k), bottomRight.y), IM_COL32(255, 219, 77, 200),
                          2.0f * s);
    }
    for (int i = 0; i < 3; ++i) {
        for (std::size_t k = 1; k < n; ++k) {
            const double a = history.at(k - 1).anglesDeg[i];
            const double b = history.at(k).anglesDeg[i];
            // A step across ±180° is the wrap of the range, not a movement.
            if (std::abs(b - a) > 180.0) continue;
            list->AddLine(ImVec2(xOf(k - 1), yOf(a)), ImVec2(xOf(k), yOf(b)), kPlotColors[i], 2.0f * s);
        }
        if (n == 1) list->AddCircleFilled(ImVec2(xOf(0), yOf(history.at(0).anglesDeg[i])), 2.5f * s, kPlotColors[i]);
    }
}

ImGuiWindowFlags fixedWindowFlags() {
    return ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
           ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;
}

// The latest jump of the quaternion side's angles, while its highlight shows.
ReadoutMarks jumpMarks(const PanelState& state, const AngleHistory* history) {
    ReadoutMarks marks;
    if (state.jumpHighlightSeconds <= 0.0 || history == nullptr) return marks;
    for (std::size_t k = history->size(); k-- > 0;) {
        const AngleSample& sample = history->at(k);
        if (!sample.jump) continue;
        marks.jump = true;
        marks.jumpStepDeg = sample.angleStepDeg;
        marks.jumpTurnDeg = sample.turnDeg;
        break;
    }
    return marks;
}

// The readouts in a narrow cell: each form one line per side, as many
// forms as `lines` allows (quaternion first, then the extracted angles,
// then the axis-angle). Returns true when the jump highlight was drawn.
bool compactReadouts(const Scene& scene, const FrameDescription& frame, const UiFonts& fonts, const ReadoutMarks& marks,
                     int lines) {
    const RotationForms* const views[2] = {&frame.euler.forms, &frame.quat.forms};
    const char* const sides[2] = {"left ", "right"};
    bool highlighted = false;
    ImGui::PushFont(fonts.mono);
    char line[160];
    const std::string angles = scene.sequence.name();
    for (int form = 0; form < 3 && lines >= 2; ++form, lines -= 2) {
        // Named angles are named once, over the two lines of angles (named
        // on each, those lines would not fit a narrow cell with "lock").
        if (form == 1 && aerospaceNamed(scene.sequence, scene.angleNames) && lines >= 3) {
            ImGui::TextColored(ink().panelDim, "%s: %s, %s, %s", angles.c_str(), angleName(scene, 0),
                               angleName(scene, 1), angleName(scene, 2));
            --lines;
        }
        for (int v = 0; v < 2; ++v) {
            const RotationForms& f = *views[v];
            if (!f.isRotation) {
                ImGui::TextColored(ink().lockText, "%s %s", sides[v], notARotationReadout(f.matrix).c_str());
                continue;
            }
            if (form == 0) {
                std::snprintf(line, sizeof line, "%s q (%.3f, %.3f, %.3f, %.3f)", sides[v], clean(f.q.w), clean(f.q.x),
                              clean(f.q.y), clean(f.q.z));
            } else if (form == 1) {
                std::snprintf(line, sizeof line, "%s %s (%.1f°, %.1f°, %.1f°)", sides[v], angles.c_str(),
                              clean(radToDeg(f.euler.anglesRad.x)), clean(radToDeg(f.euler.anglesRad.y)),
                              clean(radToDeg(f.euler.anglesRad.z)));
            } else {
                std::snprintf(line, sizeof line, "%s axis (%.2f, %.2f, %.2f) %.1f°", sides[v],
                              clean(f.axisAngle.axis.x), clean(f.axisAngle.axis.y), clean(f.axisAngle.axis.z),
                              clean(radToDeg(f.axisAngle.angleRad)));
            }
            const bool jump = form == 1 && v == 1 && marks.jump;
            if (jump) {
                highlightNextLine(line);
                highlighted = true;
            }
            ImGui::TextUnformatted(line);
            if (form == 1 && f.euler.gimbalLock) {
                ImGui::SameLine();
                ImGui::TextColored(ink().lockText, "lock");
            }
        }
    }
    ImGui::PopFont();
    return highlighted;
}

// The row of tabs over the panel's right cell: buttons, the chosen one lit
// (ImGui's own tab bar lays itself out one frame late, and an image has one
// frame).
// While a jump's highlight runs and the numbers are not shown, their tab
// is lit (kJumpFill, "↯"): the jump is seen whatever the panel shows.
// Returns true when it is.
bool sideTabs(const char* plotName, bool jumped, PanelState& state) {
    bool lit = false;
    const ImGuiStyle& style = ImGui::GetStyle();
    const struct {
        SideTab tab;
        const char* name;
    } tabs[] = {
        {SideTab::Scene, "Scene"}, {SideTab::Numbers, "Numbers"}, {SideTab::Plot, plotName}, {SideTab::Tools, "Tools"}};
    for (const auto& entry : tabs) {
        if (entry.tab != SideTab::Scene) ImGui::SameLine();
        const bool chosen = state.sideTab == entry.tab;
        const bool jump = jumped && !chosen && entry.tab == SideTab::Numbers;
        // The others plain, on the panel's own background.
        const ImVec4 fill = jump     ? ImGui::ColorConvertU32ToFloat4(kJumpFill)
                            : chosen ? ink().tabChosen
                                     : ImVec4(0.0f, 0.0f, 0.0f, 0.0f);
        ImGui::PushStyleColor(ImGuiCol_Button, fill);
        ImGui::PushStyleColor(ImGuiCol_Text, jump     ? ImVec4(1.0f, 1.0f, 1.0f, 1.0f)
                                             : chosen ? style.Colors[ImGuiCol_Text]
                                                      : ink().panelDim);
        const std::string label = jump ? std::string(entry.name) + " ↯###" + entry.name : entry.name;
        if (ImGui::Button(label.c_str())) state.sideTab = entry.tab;
        ImGui::PopStyleColor(2);
        lit = lit || jump;
    }
    return lit;
}

void panel(const Scene& scene, PanelState& state, const PanelInputs& in, PanelDrawn& drawn) {
    const FrameLayout& layout = *in.layout;
    const UiFonts& fonts = *in.fonts;
    const float s = in.uiScale;
    if (layout.panel.z <= 0 || layout.panel.w <= 0) return;
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(layout.panel.x), static_cast<float>(layout.panel.y)));
    ImGui::SetNextWindowSize(ImVec2(static_cast<float>(layout.panel.z), static_cast<float>(layout.panel.w)));
    // No background: the renderer clears the panel strip (frame.h, panelColor).
    // It never scrolls: what does not fit its cell is shortened or left out.
    ImGui::Begin("##control panel", nullptr,
                 fixedWindowFlags() | ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoBackground |
                     ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);

    // The controls at the left; the rest in tabs at the right: the Scene's
    // buttons, presets, file and path; the numbers of both sides; the
    // history plot, or the path's controls while a path is followed.
    bool controlsDone = false;
    const auto finishControls = [&] {
        // The controls are done with the Scene: what follows shows it as
        // this frame draws it.
        if (!controlsDone && in.afterControls) in.afterControls();
        controlsDone = true;
    };
    if (ImGui::BeginTable("##cells", 2, ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp)) {
        ImGui::TableSetupColumn("##controls", ImGuiTableColumnFlags_WidthStretch, 1.1f);
        ImGui::TableSetupColumn("##tabs", ImGuiTableColumnFlags_WidthStretch, 1.0f);
        ImGui::TableNextColumn();
        controls(scene, s, in.act, drawn);
        ImGui::TableNextColumn();
        // A path that starts being followed opens its tab, and so does a
        // lesson with a plot.
        if (scene.path.enabled && !state.followingShown) state.sideTab = SideTab::Plot;
        state.followingShown = scene.path.enabled;
        const char* lessonPlot = lessonPlotTab(scene.lesson.kind);
        if (lessonPlot != nullptr && state.lessonPlotShown != scene.lesson.kind) state.sideTab = SideTab::Plot;
        state.lessonPlotShown = lessonPlot != nullptr ? scene.lesson.kind : LessonKind::None;
        const char* plotName = scene.path.enabled ? "Path" : lessonPlot != nullptr ? lessonPlot : "History";
        drawn.jumpHighlight = sideTabs(plotName, jumpMarks(state, in.history).jump, state);
        switch (state.sideTab) {
            case SideTab::Scene: sceneRows(scene, state, s, in.act, drawn); break;
            case SideTab::Numbers: {
                finishControls();
                const ReadoutMarks marks = jumpMarks(state, in.history);
                const FrameDescription& frame = in.describe();
                const float lineHeight = ImGui::GetTextLineHeightWithSpacing();
                const float readoutsWidth =
                    readoutLabelWidth(fonts) + 2.0f * readoutValueWidth(fonts) + 6.0f * ImGui::GetStyle().CellPadding.x;
                const ImVec2 avail = ImGui::GetContentRegionAvail();
                // The rows' lines, and the jump's; named angles take two more.
                const bool named = aerospaceNamed(scene.sequence, scene.angleNames);
                if (readoutsWidth <= avail.x && (named ? 11.0f : 9.0f) * lineHeight <= avail.y)
                    drawn.jumpHighlight |= readouts(scene, frame, fonts, marks);
                else
                    drawn.jumpHighlight |=
                        compactReadouts(scene, frame, fonts, marks, static_cast<int>(avail.y / lineHeight));
                break;
            }
            case SideTab::Plot:
                if (scene.path.enabled) {
                    drawPathControls(scene, fonts, s, in.act);
                } else if (lessonPlot != nullptr) {
                    finishControls();
                    drawn.lessonPlot = drawLessonPanelPlot(in.describe(), fonts, s);
                } else {
                    finishControls();
                    if (in.history != nullptr) historyPlot(scene, *in.history, fonts, s);
                }
                break;
            case SideTab::Tools:
                finishControls();
                drawn.tools = drawToolsTab(scene, state.tools, s, in.act);
                break;
        }
        ImGui::EndTable();
    }
    finishControls();
    ImGui::End();
}

void messageBanner(const PanelState& state, const PanelInputs& in, PanelDrawn& drawn) {
    if (state.message.empty()) return;
    const FrameLayout& frame = *in.layout;
    const float s = in.uiScale;
    const bool error = state.messageKind == MessageKind::Error;
    // Over the caption band (its text gives way while a message shows),
    // never over a view's readouts or the lock meter; its bottom on the
    // views' bottom when there is no band.
    const glm::ivec4 band = frame.caption;
    const float bottom = static_cast<float>(band.y + band.w);
    const float maxWidth = std::max(100.0f * s, static_cast<float>(frame.width) - 40.0f * s);
    ImGui::SetNextWindowPos(ImVec2(0.5f * static_cast<float>(frame.width), bottom), ImGuiCond_Always,
                            ImVec2(0.5f, 1.0f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(maxWidth, static_cast<float>(band.w)), ImVec2(maxWidth, FLT_MAX));
    ImGui::PushStyleColor(ImGuiCol_WindowBg,
                          error ? ImVec4(0.45f, 0.08f, 0.07f, 1.0f) : ImVec4(0.10f, 0.26f, 0.20f, 1.0f));
    // A banner that took focus when it appears would close an open combo and
    // end typing in the file field.
    ImGui::Begin("##message", nullptr,
                 fixedWindowFlags() | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing |
                     ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoScrollbar);
    ImGui::PushFont(in.fonts->heading);
    ImGui::TextUnformatted(error ? "Error: nothing was changed" : "Note");
    ImGui::PopFont();
    const float padding = 2.0f * ImGui::GetStyle().WindowPadding.x;
    const float textWidth = std::min(ImGui::CalcTextSize(state.message.c_str()).x, maxWidth - padding);
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + textWidth);
    ImGui::TextUnformatted(state.message.c_str());
    ImGui::PopTextWrapPos();
    if (error && ImGui::Button("Dismiss (Esc)")) in.act(cmd::DismissMessage{});
    ImGui::End();
    ImGui::PopStyleColor();
    drawn.messageBanner = true;
    drawn.errorBanner = error;
}

// The shortcuts in as many pairs of columns (one to three) as gives them
// the largest text that fits the window whole: a reference card the
// lecturer reads up close, shrunk where the body size would not fit.
void helpOverlay(const PanelState& state, const PanelInputs& in, PanelDrawn& drawn) {
    if (!state.showHelp) return;
    const FrameLayout& frame = *in.layout;
    const ImGuiStyle& style = ImGui::GetStyle();
    const std::vector<Shortcut>& list = shortcuts();
    float keysWidth = 0.0f;
    float actionWidth = 0.0f;
    for (const Shortcut& shortcut : list) {
        keysWidth = std::max(keysWidth, ImGui::CalcTextSize(shortcut.keys).x);
        actionWidth = std::max(actionWidth, ImGui::CalcTextSize(shortcut.action).x);
    }
    // Text scales with the font scale f, paddings do not: f is the largest
    // for which the rows, the heading and the paddings fit.
    const float lineHeight = ImGui::GetTextLineHeight();
    const float headingHeight = in.fonts->heading->FontSize;
    const float fixedHeight = 2.0f * style.WindowPadding.y + 4.0f * style.ItemSpacing.y;
    const float fixedWidth = 2.0f * style.WindowPadding.x;
    const float availableWidth = 0.96f * static_cast<float>(frame.width);
    const float availableHeight = 0.96f * static_cast<float>(frame.height);
    int pairs = 1;
    float fontScale = 0.0f;
    for (int p = 1; p <= 3; ++p) {
        const float rows = static_cast<float>((static_cast<int>(list.size()) + p - 1) / p);
        const float pairPadding = 4.0f * style.CellPadding.x + 2.0f * style.ItemSpacing.x;
        const float byWidth = (availableWidth - fixedWidth - static_cast<float>(p) * pairPadding) /
                              (static_cast<float>(p) * (keysWidth + actionWidth));
        const float byHeight =
            (availableHeight - fixedHeight - rows * 2.0f * style.CellPadding.y) / (rows * lineHeight + headingHeight);
        const float f = std::min({1.0f, byWidth, byHeight});
        if (f > fontScale + 1e-3f) {
            fontScale = f;
            pairs = p;
        }
    }
    fontScale = std::max(fontScale, 0.2f);
    const int rows = (static_cast<int>(list.size()) + pairs - 1) / pairs;
    ImGui::SetNextWindowPos(ImVec2(0.5f * static_cast<float>(frame.width), 0.5f * static_cast<float>(frame.height)),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.96f);
    ImGui::Begin("##help", nullptr,
                 fixedWindowFlags() | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing |
                     ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoScrollbar);
    ImGui::SetWindowFontScale(fontScale);
    ImGui::PushFont(in.fonts->heading);
    ImGui::TextUnformatted("Keys and mouse");
    ImGui::PopFont();
    ImGui::SameLine();
    ImGui::TextColored(ink().panelDim, "   F1, ? or Esc closes this");
    ImGui::Separator();
    if (ImGui::BeginTable("##shortcuts", 2 * pairs, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) {
        for (int r = 0; r < rows; ++r) {
            for (int p = 0; p < pairs; ++p) {
                const std::size_t k = static_cast<std::size_t>(p * rows + r);
                ImGui::TableNextColumn();
                if (k < list.size()) ImGui::TextColored(ink().jumpText, "%s", list[k].keys);
                ImGui::TableNextColumn();
                if (k < list.size()) ImGui::TextUnformatted(list[k].action);
            }
        }
        ImGui::EndTable();
    }
    ImGui::End();
    drawn.help = true;
}

}  // namespace

const char* paletteLabel(Palette palette) {
    switch (palette) {
        case Palette::Standard: return "standard";
        case Palette::Safe: return "colour-blind safe";
    }
    return "standard";
}

std::string notARotationReadout(const glm::dmat3& matrix) {
    // The drift lesson's view writes the same number as %.2e
    // (scene/lesson_drift.cpp): float's own round-off, about 1e-4, showed as
    // 0.000 in three fixed decimals beside the view's 7.63e-05.
    return formatted("not a rotation: ‖RᵀR−I‖ %.2e", orthogonalityError(matrix));
}

std::string anglesDrivenBy(const Scene& scene) {
    switch (scene.lesson.kind) {
        case LessonKind::Rotation2D: return "θ drives this step: its slider, or the plane";
        case LessonKind::Drift: return "the products, step and round-off drive it";
        case LessonKind::Optimiser: return "the iteration drives this step";
        case LessonKind::QuaternionSphere:
            if (lessonOwnsViews(scene)) return "θ drives this step: its slider";
            break;
        case LessonKind::LockTurn: return "the turn drives this step: its slider";
        case LessonKind::Sandwich: return "θ and the scale s of q drive this step";
        case LessonKind::QuatLerp: return "t and the shorter arc drive this step";
        case LessonKind::Hamilton: return "a and b drive this step";
        case LessonKind::Composition: return "t drives this step: move 1, then move 2";
        case LessonKind::None: break;
    }
    if (scene.path.enabled) return "the path drives them: its tab, or follow off";
    return {};
}

const std::vector<Shortcut>& shortcuts() {
    static const std::vector<Shortcut> list = {
        {"drag in a view", "orbit the camera (both views)"},
        {"wheel in a view", "zoom"},
        {"C or Home", "reset the camera"},
        {"Q / A", "α + 5° / − 5° (with Shift: 1°)"},
        {"W / S", "β + 5° / − 5°"},
        {"E / D", "γ + 5° / − 5°"},
        {"ctrl+click a slider", "type a value"},
        {"Space or Enter", "quaternion side ← Euler side (in the tour Space is next step)"},
        {"Backspace", "reset both sides to the identity"},
        {"B", "quaternion side turns about world / body axes"},
        {"I", "intrinsic / extrinsic"},
        {"1 … 9", "presets 1 to 9"},
        {"PageDown / PageUp", "next / previous preset (in the tour: step)"},
        {"T", "lecture tour on / off"},
        {"in the tour: PageDown, →, Space", "next step (PageUp, ←: previous)"},
        {"Tab", "show / hide the panel"},
        {"H", "show / hide the scene's title and caption"},
        {"V", "palette: standard / colour-blind safe"},
        {"Ctrl+O / Ctrl+S", "open / save the file named in the panel"},
        {"drop a file", ".json scene, .glb or .gltf model"},
        {"F12 or P", "screenshot: gimbal-lab-<time>.png in the current folder"},
        {"F11", "fullscreen on / off"},
        {"Ctrl+= / Ctrl+−", "larger / smaller text and panel"},
        {"F1 or ?", "this help"},
        {"Esc", "close help, dismiss an error, leave fullscreen"},
        {"Ctrl+Q", "quit"},
    };
    return list;
}

PanelDrawn drawControlPanel(const Scene& scene, PanelState& state, const PanelInputs& inputs) {
    PanelDrawn drawn;
    panel(scene, state, inputs, drawn);
    messageBanner(state, inputs, drawn);
    helpOverlay(state, inputs, drawn);
    return drawn;
}

void showMessage(PanelState& state, MessageKind kind, std::string text) {
    // One line of bounded length, whatever a file name or a file held.
    state.message = oneLine(text);
    state.messageKind = kind;
    state.messageSeconds = kind == MessageKind::Note ? kNoteSeconds : 0.0;
}

bool advancePanelTimers(PanelState& state, double seconds) {
    bool running = false;
    if (state.jumpHighlightSeconds > 0.0) {
        state.jumpHighlightSeconds = std::max(0.0, state.jumpHighlightSeconds - seconds);
        running = true;
    }
    if (!state.message.empty() && state.messageKind == MessageKind::Note) {
        state.messageSeconds -= seconds;
        if (state.messageSeconds <= 0.0) state.message.clear();
        running = true;
    }
    return running;
}

}  // namespace gimbal
