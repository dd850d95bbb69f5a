#include "ui/tools_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ui/im_color.h"
#include "ui/lesson_draw.h"

namespace gimbal {

namespace {

// The numbers as the tab prints them: degrees to a tenth, radians and
// quaternion components to three decimals (the Numbers tab's q); −0 and
// print noise as 0.
double clean(double v) { return std::abs(v) < 5e-5 ? 0.0 : v; }

std::string numberText(const ToolValue& value, int decimals) {
    char text[48];
    if (value.unit == ToolUnit::Deg)
        std::snprintf(text, sizeof text, "%.1f°", clean(value.value));
    else
        std::snprintf(text, sizeof text, "%.*f", decimals, clean(value.value));
    return text;
}

// In the tool's order of arguments, a space apart (no brackets: the cell
// is narrow); radians say so once, degrees by their sign. Radians and
// quaternion numbers to `decimals`.
std::string numbersText(const ToolForm& form, int decimals) {
    std::string text;
    for (std::size_t n = 0; n < form.values.size(); ++n)
        text += (n > 0 ? " " : "") + numberText(form.values[n], decimals);
    if (!form.quaternion && toolConvention(form.tool).angleUnit == ToolUnit::Rad) text += " rad";
    return text;
}

const char* unitText(const ToolForm& form) {
    if (form.quaternion) return "";
    switch (toolConvention(form.tool).angleUnit) {
        case ToolUnit::Rad: return "rad";
        case ToolUnit::Deg: return "deg";
        case ToolUnit::None: break;
    }
    return "";
}

// The order the tool's angles make in its own axes, as the lab writes a
// sequence (uppercase about the body's axes, lowercase about fixed ones).
std::string orderText(const ToolForm& form) {
    if (form.quaternion) return "x,y,z,w";
    return eulerRecipe(form.tool, form.variant).seq.name();
}

// The form the tab shows for a tool: its angles, or its quaternion where
// it writes no angles or the typing row asks for it.
ToolForm formFor(Tool tool, const Quat& unitQ, const std::string& variant, bool quaternion) {
    const std::vector<ToolForm> forms = toToolForms(tool, unitQ, variant);
    for (const ToolForm& form : forms) {
        if (form.quaternion == quaternion) return form;
    }
    return forms.front();
}

// The choices of the typing row's second combo: the tool's orders or
// modes, and "x,y,z,w" where it writes a quaternion too.
struct FormChoice {
    std::string label;
    std::string variant;
    bool quaternion = false;
};

std::vector<FormChoice> formChoices(Tool tool) {
    const ToolConvention& c = toolConvention(tool);
    std::vector<FormChoice> choices;
    if (c.writesAngles) {
        if (c.variants.empty()) {
            choices.push_back({eulerRecipe(tool, "").seq.name(), "", false});
        } else {
            for (const std::string& variant : c.variants) choices.push_back({variant, variant, false});
        }
    }
    if (c.writesQuat) choices.push_back({"x,y,z,w", "", true});
    return choices;
}

void typingRow(const Quat& unitQ, ToolsTabState& state, float s, const CommandSink& act) {
    const ImGuiStyle& style = ImGui::GetStyle();
    // The combos without their arrows: the numbers need the room.
    ImGui::SetNextItemWidth(ImGui::CalcTextSize("aerospace").x + 2.0f * style.FramePadding.x);
    if (ImGui::BeginCombo("##tool", toolShortName(state.tool),
                          ImGuiComboFlags_HeightLargest | ImGuiComboFlags_NoArrowButton)) {
        for (Tool tool : allTools()) {
            const bool selected = tool == state.tool;
            if (ImGui::Selectable(toolShortName(tool), selected) && !selected) {
                state.tool = tool;
                state.variant.clear();
                state.quaternion = !toolConvention(tool).writesAngles;
            }
            if (selected) ImGui::SetItemDefaultFocus();
        }
        ImGui::EndCombo();
    }
    const std::vector<FormChoice> choices = formChoices(state.tool);
    const ToolForm form = formFor(state.tool, unitQ, state.variant, state.quaternion);
    if (choices.size() > 1) {
        ImGui::SameLine();
        const std::string current = form.quaternion ? "x,y,z,w" : orderText(form);
        float widest = 0.0f;
        for (const FormChoice& choice : choices) widest = std::max(widest, ImGui::CalcTextSize(choice.label.c_str()).x);
        ImGui::SetNextItemWidth(widest + 2.0f * style.FramePadding.x);
        if (ImGui::BeginCombo("##form", current.c_str(),
                              ImGuiComboFlags_HeightLargest | ImGuiComboFlags_NoArrowButton)) {
            for (const FormChoice& choice : choices) {
                const bool selected =
                    choice.quaternion == form.quaternion && (choice.quaternion || choice.label == current);
                if (ImGui::Selectable(choice.label.c_str(), selected)) {
                    state.variant = choice.variant;
                    state.quaternion = choice.quaternion;
                }
                if (selected) ImGui::SetItemDefaultFocus();
            }
            ImGui::EndCombo();
        }
    }
    ImGui::SameLine();
    std::string names;
    for (const ToolValue& value : form.values) names += (names.empty() ? "" : ",") + std::string(value.name);
    const char* unit = unitText(form);
    const std::string after = *unit != '\0' ? names + " " + unit : names;
    const float afterWidth = ImGui::CalcTextSize(after.c_str()).x + style.ItemSpacing.x;
    const int count = static_cast<int>(form.values.size());
    const bool namesFit = ImGui::GetContentRegionAvail().x - afterWidth >= static_cast<float>(count) * 64.0f * s;
    ImGui::SetNextItemWidth(std::max(40.0f * s, ImGui::GetContentRegionAvail().x - (namesFit ? afterWidth : 0.0f)));
    double numbers[4] = {0.0, 0.0, 0.0, 0.0};
    for (int n = 0; n < count; ++n) numbers[n] = clean(form.values[static_cast<std::size_t>(n)].value);
    // Enter sends the row: the number typed, and the others as they stand
    // (at full precision, not as printed).
    if (ImGui::InputScalarN("##typed", ImGuiDataType_Double, numbers, count, nullptr, nullptr,
                            form.values.front().unit == ToolUnit::Deg ? "%.1f" : "%.3f",
                            ImGuiInputTextFlags_EnterReturnsTrue))
        act(cmd::SetOrientationFromTool{state.tool, form.quaternion ? std::string() : form.variant,
                                        std::vector<double>(numbers, numbers + count)});
    if (namesFit) {
        ImGui::SameLine();
        ImGui::AlignTextToFramePadding();
        ImGui::TextColored(ink().panelDim, "%s", after.c_str());
    }
}

// ◀ ▶ at the right of the row of tabs, where they fit; none when every
// tool fits the table.
void pager(ToolsTabState& state, int rows) {
    const int count = static_cast<int>(allTools().size());
    state.firstRow = std::clamp(state.firstRow, 0, std::max(0, count - rows));
    if (rows >= count) return;
    const ImGuiStyle& style = ImGui::GetStyle();
    const float button = ImGui::CalcTextSize("◀").x + 2.0f * style.FramePadding.x;
    const float buttons = 2.0f * button + style.ItemSpacing.x;
    // The cursor stands at the start of the line under the tabs.
    const float right = ImGui::GetCursorScreenPos().x + ImGui::GetContentRegionAvail().x;
    const float lastTab = ImGui::GetItemRectMax().x;
    if (right - lastTab - style.ItemSpacing.x < buttons) return;
    ImGui::SameLine();
    ImGui::SetCursorScreenPos(ImVec2(right - buttons, ImGui::GetCursorScreenPos().y));
    ImGui::BeginDisabled(state.firstRow == 0);
    if (ImGui::Button("◀")) state.firstRow = std::max(0, state.firstRow - rows);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(state.firstRow + rows >= count);
    if (ImGui::Button("▶")) state.firstRow = std::min(count - rows, state.firstRow + rows);
    ImGui::EndDisabled();
}

}  // namespace

const char* toolShortName(Tool tool) {
    switch (tool) {
        case Tool::ThreeJs: return "three.js";
        case Tool::Unity: return "Unity";
        case Tool::Unreal: return "Unreal";
        case Tool::Ros: return "ROS";
        case Tool::Aerospace: return "aerospace";
        case Tool::Blender: return "Blender";
        case Tool::Gltf: return "glTF";
        case Tool::Eigen: return "Eigen";
        case Tool::Glm: return "GLM";
        case Tool::Scipy: return "scipy";
    }
    return "";
}

std::string toolAxesBrief(Tool tool, AxesBrief length) {
    const bool shortest = length != AxesBrief::Words;
    const ToolConvention& c = toolConvention(tool);
    const bool left = glm::determinant(c.fromOurs) < 0.0;
    const std::string handed = shortest ? (left ? "L" : "R") : (left ? "left," : "right,");
    // The tools with no axes of their own take the numbers as given: here
    // in ours, z up.
    if (!shortest && std::string(c.axes).find("as given") != std::string::npos) return handed + " as given";
    // Our up is +z: where the tool's axes put it.
    const glm::dvec3 up = c.fromOurs * glm::dvec3(0.0, 0.0, 1.0);
    for (int k = 0; k < 3; ++k) {
        if (std::abs(up[k]) < 0.5) continue;
        const char* way = length == AxesBrief::Arrows ? (up[k] > 0.0 ? "↑" : "↓") : (up[k] > 0.0 ? " up" : " down");
        return handed + " " + static_cast<char>('x' + k) + way;
    }
    return handed;
}

ToolsTabDrawn drawToolsTab(const Scene& scene, ToolsTabState& state, float s, const CommandSink& act) {
    ToolsTabDrawn drawn;
    const Quat unitQ = scene.quatState;
    const ImGuiStyle& style = ImGui::GetStyle();
    // The rows of the table that fit under the typing row.
    const float rowHeight = ImGui::GetTextLineHeight() + 2.0f * style.CellPadding.y;
    const float below = ImGui::GetContentRegionAvail().y - ImGui::GetFrameHeightWithSpacing() - style.CellPadding.y;
    const int count = static_cast<int>(allTools().size());
    const int rows = std::clamp(static_cast<int>(std::floor(below / rowHeight)), 0, count);
    pager(state, std::max(rows, 1));
    if (!draw::roomForRow()) return drawn;
    typingRow(unitQ, state, s, act);
    drawn.typingRow = true;
    if (rows <= 0) return drawn;
    struct Row {
        Tool tool;
        bool typing;
        std::string axes;
        std::string axesShort;
        std::string axesArrows;
        std::string order;
        std::string numbers;  // radians to three decimals
        std::string numbersShort;  // to two, where three leave no room for the axes
        bool lock;
    };
    std::vector<Row> shown;
    for (int r = state.firstRow; r < std::min(count, state.firstRow + rows); ++r) {
        const Tool tool = allTools()[static_cast<std::size_t>(r)];
        const bool typing = tool == state.tool;
        const ToolForm form = typing ? formFor(tool, unitQ, state.variant, state.quaternion)
                                     : formFor(tool, unitQ, "", !toolConvention(tool).writesAngles);
        shown.push_back({tool, typing, toolAxesBrief(tool, AxesBrief::Words), toolAxesBrief(tool, AxesBrief::Letters),
                         toolAxesBrief(tool, AxesBrief::Arrows), orderText(form), numbersText(form, 3),
                         numbersText(form, 2), form.gimbalLock});
    }
    // Half the panel's cell padding between the columns: the numbers need the room.
    ImGui::PushStyleVar(ImGuiStyleVar_CellPadding, ImVec2(0.5f * style.CellPadding.x, style.CellPadding.y));
    const float padding = 2.0f * style.CellPadding.x;
    const float avail = ImGui::GetContentRegionAvail().x;
    // Each column as wide as its widest entry (set, not fitted: a fitted
    // column takes its width a frame late, and an image has one frame).
    const auto widest = [&](auto text) {
        float width = 0.0f;
        for (const Row& row : shown) width = std::max(width, ImGui::CalcTextSize(text(row).c_str()).x);
        return width;
    };
    const float lock = ImGui::CalcTextSize("lock").x + style.ItemSpacing.x;
    const auto numbersWidth = [&](bool shortened) {
        float width = 0.0f;
        for (const Row& row : shown)
            width = std::max(width, ImGui::CalcTextSize((shortened ? row.numbersShort : row.numbers).c_str()).x +
                                        (row.lock ? lock : 0.0f));
        return width;
    };
    const float nameWidth = widest([](const Row& row) { return std::string(toolShortName(row.tool)); });
    const float orderWidth = widest([](const Row& row) { return row.order; });
    // Where the four do not fit, the axes are shortened ("L y up"), then the
    // radians to two decimals, then the axes to arrows ("L y↑"), then left
    // out, then the order.
    struct Fit {
        AxesBrief axes;
        bool numbersShort;
    };
    const auto axesOf = [](const Row& row, AxesBrief length) {
        switch (length) {
            case AxesBrief::Words: return row.axes;
            case AxesBrief::Letters: return row.axesShort;
            case AxesBrief::Arrows: break;
        }
        return row.axesArrows;
    };
    const auto axesWidth = [&](AxesBrief length) {
        return widest([&](const Row& row) { return axesOf(row, length); });
    };
    const Fit fits[] = {
        {AxesBrief::Words, false}, {AxesBrief::Letters, false}, {AxesBrief::Letters, true}, {AxesBrief::Arrows, true}};
    Fit fit{AxesBrief::Arrows, true};
    bool withAxes = false;
    for (const Fit& f : fits) {
        if (nameWidth + axesWidth(f.axes) + orderWidth + numbersWidth(f.numbersShort) + 4.0f * padding <= avail) {
            fit = f;
            withAxes = true;
            break;
        }
    }
    const float widths[4] = {nameWidth, axesWidth(fit.axes), orderWidth, numbersWidth(fit.numbersShort)};
    const bool withOrder = withAxes || nameWidth + orderWidth + widths[3] + 3.0f * padding <= avail;
    const int columns = 2 + (withAxes ? 1 : 0) + (withOrder ? 1 : 0);
    if (!ImGui::BeginTable("##tools", columns, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_NoPadOuterX)) {
        ImGui::PopStyleVar();
        return drawn;
    }
    drawn.rows = static_cast<int>(shown.size());
    drawn.axes = withAxes;
    drawn.order = withOrder;
    ImGui::TableSetupColumn("##tool", ImGuiTableColumnFlags_WidthFixed, widths[0]);
    if (withAxes) ImGui::TableSetupColumn("##axes", ImGuiTableColumnFlags_WidthFixed, widths[1]);
    if (withOrder) ImGui::TableSetupColumn("##order", ImGuiTableColumnFlags_WidthFixed, widths[2]);
    ImGui::TableSetupColumn("##numbers", ImGuiTableColumnFlags_WidthFixed, widths[3]);
    for (const Row& row : shown) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        if (row.typing)
            ImGui::TextUnformatted(toolShortName(row.tool));
        else
            ImGui::TextColored(ink().panelDim, "%s", toolShortName(row.tool));
        if (withAxes) {
            ImGui::TableNextColumn();
            ImGui::TextColored(ink().panelDim, "%s", axesOf(row, fit.axes).c_str());
        }
        if (withOrder) {
            ImGui::TableNextColumn();
            ImGui::TextColored(ink().panelDim, "%s", row.order.c_str());
        }
        // The numbers in the body font, not the readouts' mono: its spaces
        // and points are narrow, and a page with glTF's four numbers fits.
        ImGui::TableNextColumn();
        ImGui::TextUnformatted((fit.numbersShort ? row.numbersShort : row.numbers).c_str());
        if (row.lock) {
            ImGui::SameLine();
            ImGui::TextColored(ink().lockText, "lock");
        }
    }
    ImGui::EndTable();
    ImGui::PopStyleVar();
    return drawn;
}

}  // namespace gimbal
