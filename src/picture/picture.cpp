#include "picture/picture.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "ui/lesson_draw.h"
#include "ui/overlay.h"

namespace gimbal {

namespace {

// Body text's capital height as a share of the picture's shorter side at
// the lecturer's scale 1: slide text is 3–4 % of the screen height, and at
// 2.5 % it still reads from the back of a hall of 200.
constexpr double kCapHeightShare = 0.025;
constexpr double kUiScaleQuantum = 0.125;
constexpr double kMinScale = 0.25;
constexpr double kMaxScale = 16.0;
constexpr double kMaxPanelShare = 0.5;

// The caption band's lines: the caption's, wrapped at the band's width, or
// (with no caption) room for the lock sentence where the lock meter shows;
// at most kMaxCaptionLines, a longer caption is shortened.
int captionLines(const Scene& scene, const PictureOptions& options, const UiContext& ui) {
    const std::string text = captionText(scene.title, scene.caption);
    if (text.empty()) return scene.view.showLockMeter ? 2 : 0;
    const float size = kBodyFontPixels * ui.uiScale();
    const float wrap = static_cast<float>(options.width) - 2.0f * (draw::margin(ui.uiScale()) + 6.0f * ui.uiScale());
    if (wrap <= size) return 1;
    const float height = draw::textSize(ui.fonts().body, size, text, wrap).y;
    return std::clamp(static_cast<int>(std::ceil(height / size - 0.01f)), 1, kMaxCaptionLines);
}

// The panel's height: its controls' column holds kPanelRows rows of widgets
// (ImGui's style is scaled with the fonts), at most kMaxPanelShare of the
// picture.
int panelHeightFor(int height, float uiScale) {
    const ImGuiStyle& style = ImGui::GetStyle();
    const float row = kBodyFontPixels * uiScale + 2.0f * style.FramePadding.y + style.ItemSpacing.y;
    const float rows = static_cast<float>(kPanelRows) * row - style.ItemSpacing.y;
    const float wanted = rows + 2.0f * style.WindowPadding.y + 2.0f * style.CellPadding.y;
    return std::min(static_cast<int>(std::ceil(wanted)), static_cast<int>(kMaxPanelShare * height));
}

}  // namespace

FrameOptions pictureFrameOptions(const Scene& scene, const PictureOptions& options, const UiContext& ui) {
    FrameOptions frameOptions;
    frameOptions.width = options.width;
    frameOptions.height = options.height;
    frameOptions.showPanel = options.showPanel;
    frameOptions.panelHeight = options.panelHeight;
    frameOptions.uiScale = ui.uiScale();
    frameOptions.showText = options.showText;
    frameOptions.theme = ui.theme();
    frameOptions.captionHeight =
        options.showText ? captionBandHeight(captionLines(scene, options, ui), ui.uiScale()) : 0;
    if (options.showPanel && options.panelHeight == 0)
        frameOptions.panelHeight = panelHeightFor(options.height, ui.uiScale());
    return frameOptions;
}

BuiltPicture buildPicture(UiContext& ui, Scene& scene, const PictureOptions& options, const PanelDrawer& panel) {
    const FrameOptions frameOptions = pictureFrameOptions(scene, options, ui);
    const FrameLayout layout = layoutFrame(frameOptions);

    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(options.width), static_cast<float>(options.height));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.DeltaTime = options.deltaSeconds > 0.0f ? options.deltaSeconds : 1.0f / 60.0f;
    std::optional<FrameDescription> described;
    const FrameSource describe = [&]() -> const FrameDescription& {
        if (!described) described = describeFrame(scene, frameOptions);
        return *described;
    };
    ImGui::NewFrame();
    if (panel) panel(scene, layout, describe);
    // After the panel: the frame shows the Scene as the panel left it.
    BuiltPicture built;
    built.layout = layout;
    built.frame = describe();
    OverlayExtras extras;
    extras.badge = options.badge;
    built.boxes = drawOverlay(built.frame, ui.fonts(), ui.uiScale(), extras);
    ImGui::Render();
    return built;
}

Result<FrameDescription> drawPicture(Renderer& renderer, UiContext& ui, Scene& scene, const PictureOptions& options,
                                     const PanelDrawer& panel, GLuint targetFramebuffer) {
    BuiltPicture built = buildPicture(ui, scene, options, panel);
    auto rendered = renderer.render(built.frame, ImGui::GetDrawData(), targetFramebuffer);
    if (!rendered) return Result<FrameDescription>::failure(rendered.error());
    return Result<FrameDescription>::success(std::move(built.frame));
}

PanelDrawer stillControlPanel(const UiContext& ui, SideTab tab) {
    // An image takes no input: the panel shows the Scene and changes nothing.
    return [&ui, tab](Scene& scene, const FrameLayout& layout, const FrameSource& describe) {
        PanelState state;
        state.sideTab = tab;
        // Another tab asked for stays open: a followed path or a lesson's
        // plot opens its own only in the window's first frame.
        if (tab != SideTab::Scene) {
            state.followingShown = scene.path.enabled;
            state.lessonPlotShown = scene.lesson.kind;
        }
        // As the window's first frame: the start orientation is the plot's first sample.
        AngleHistory history;
        recordQuatSide(history, scene);
        PanelInputs inputs;
        inputs.layout = &layout;
        inputs.describe = describe;
        inputs.fonts = &ui.fonts();
        inputs.uiScale = ui.uiScale();
        inputs.history = &history;  // inputs.act: nothing is asked of an image
        drawControlPanel(scene, state, inputs);
    };
}

void uploadFonts(Renderer& renderer, const UiContext& ui) {
    unsigned char* pixels = nullptr;
    int width = 0;
    int height = 0;
    ui.fontAtlas(&pixels, &width, &height);
    renderer.setUiFontAtlas(pixels, width, height);
}

float uiScaleFor(int width, int height, double contentScale, double userScale) {
    // The shorter side: a landscape picture's height, a portrait one's width
    // (so a portrait picture shows the landscape layout turned on its side).
    const double shortSide = std::max(1, std::min(width, height));
    const double bySize = kCapHeightShare * shortSide / (kBodyFontPixels * kCapHeightPerFontPixel);
    const double automatic = std::max(bySize, 0.75 * contentScale);
    const double scale = std::clamp(userScale * automatic, kMinScale, kMaxScale);
    // Rounded up, so the quantum never takes text below its share.
    return static_cast<float>(std::ceil(scale / kUiScaleQuantum - 1e-9) * kUiScaleQuantum);
}

}  // namespace gimbal
