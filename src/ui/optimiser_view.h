// optimiser_view.h — the optimiser lab's plot and controls (LessonKind::
// Optimiser, scene/optimiser_frame.h), drawn with ImGui.
//
// - drawOptimiserPlot: over the views, in frame.lesson.area: the error of
//   both optimisers against the iteration on a log scale, the iteration
//   shown marked, each curve ending where its run stopped.
//   With the panel shown the plot is its "Error" tab instead
//   (drawOptimiserPanelPlot).
// - drawOptimiserControls: the preset, the method and the iteration shown.
// No GL here.
#pragma once

#include "lab/commands.h"
#include "scene/frame.h"
#include "ui/lesson_view.h"
#include "ui/ui_context.h"

#include <string>

struct ImDrawList;

namespace gimbal {

void drawOptimiserPlot(const FrameDescription& frame, const UiFonts& fonts, float uiScale, const LessonSpace& space);
// The same plot in the panel's cell from `min` to `max` (the current ImGui
// window's draw list), while the panel is shown.
void drawOptimiserPanelPlot(const FrameDescription& frame, const UiFonts& fonts, float uiScale, ImVec2 min, ImVec2 max);

// What they change goes to `act` as a SetLesson.
void drawOptimiserControls(const Scene& scene, float labelWidth, const CommandSink& act);

}  // namespace gimbal
