// tools_panel.h — the panel's Tools tab: the quaternion side's orientation
// as other tools write it (core/conventions.h, docs/conventions.md), and a
// row to type numbers in one of them.
//
// Features:
// - one row per tool: its name, its axes (handedness and which axis is up),
//   the order its angles make in its own axes ("ZXY", lowercase for fixed
//   axes, as the lab's sequences; "x,y,z,w" for a quaternion), and its
//   numbers as it prints them, with their unit (Unity's in [0°, 360°), three.js's
//   and Blender's with their own lock rules); as many rows as fit the cell,
//   the rest a page away (◀ ▶ beside the tabs);
// - the typing row: a tool, its order or form, and its numbers, editable;
//   Enter sends them (cmd::SetOrientationFromTool), and the lab turns both
//   sides to them or shows the error of a bad number.
// Call between ImGui::NewFrame() and ImGui::Render(); no GL here.
#pragma once

#include "core/conventions.h"
#include "lab/commands.h"
#include "scene/scene.h"

#include <string>

namespace gimbal {

// What the Tools tab keeps between frames (in PanelState).
struct ToolsTabState {
    Tool tool = Tool::ThreeJs;  // the typing row's tool
    std::string variant;  // its order or mode; "" for the tool's default
    bool quaternion = false;  // a tool that writes both: its (x, y, z, w) instead of its angles
    int firstRow = 0;  // the table's first tool, when not all fit
};

// The short name the tab gives a tool ("three.js", "Unreal", "ROS").
const char* toolShortName(Tool tool);
// Its axes in a few words, at three lengths: "left, y up", "right, z down",
// "right, as given"; "L y up", "R z down"; "L y↑", "R z↓". The short ones
// give "z up" for the tools that take the lab's axes as given.
enum class AxesBrief { Words, Letters, Arrows };
std::string toolAxesBrief(Tool tool, AxesBrief length = AxesBrief::Words);

// What the tab drew, for the layout tests.
struct ToolsTabDrawn {
    bool typingRow = false;
    int rows = 0;  // tools in the table
    bool axes = false;  // its axes column was shown
    bool order = false;  // and its order column
};

// Draws the tab in the rest of the current cell; the first widgets continue
// the row of tabs (the page buttons).
ToolsTabDrawn drawToolsTab(const Scene& scene, ToolsTabState& state, float uiScale, const CommandSink& act);

}  // namespace gimbal
