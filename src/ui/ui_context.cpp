#include "ui/ui_context.h"

#include <imgui.h>

#include "scene/frame.h"

#include <cassert>
#include <cstdlib>
#include <new>
#include <string_view>

namespace gimbal {

std::string_view fontFile(std::string_view fileName);  // embedded at build time

namespace {

const ImWchar kGlyphRanges[] = {
    0x0020, 0x00FF,  // Basic Latin, Latin-1 (°, ·, ×, ², ³, ¹)
    0x0100, 0x017F,  // Latin Extended-A (ŷ for unit vectors)
    0x0370, 0x03FF,  // Greek
    0x1D00, 0x1DBF,  // phonetic extensions (ᵀ for transposes)
    0x2010, 0x2027,  // dashes, bullets, ‖
    0x2070, 0x209F,  // superscripts and subscripts (⁻¹)
    0x2190, 0x21FF,  // arrows
    0x2200, 0x22FF,  // mathematical operators (√, ≈, ≤, ∥)
    0x25A0, 0x25FF,  // geometric shapes (▶ ■)
    0,
};

ImFont* addFont(const char* fileName, float pixels, bool merge = false) {
    const std::string_view data = fontFile(fileName);
    assert(!data.empty() && "font not embedded");
    ImFontConfig config;
    config.MergeMode = merge;
    config.FontDataOwnedByAtlas = false;  // the bytes live in the binary
    config.OversampleH = 2;
    config.OversampleV = 1;
    config.PixelSnapH = true;
    return ImGui::GetIO().Fonts->AddFontFromMemoryTTF(const_cast<char*>(data.data()), static_cast<int>(data.size()),
                                                      pixels, &config, kGlyphRanges);
}

// ImGui's default allocator returns null when memory runs out, and ImGui
// writes through it (a segfault in GetTexDataAsRGBA32 for a font atlas at
// --size 8192x8192 under a 1 GiB limit). This one does what operator new does:
// the shell's new handler (one line, exit 1: io/signals.h), else bad_alloc.
void* allocateOrThrow(std::size_t bytes, void*) {
    void* memory = std::malloc(bytes);
    if (memory == nullptr && bytes != 0) {
        if (const std::new_handler handler = std::get_new_handler()) handler();
        throw std::bad_alloc();
    }
    return memory;
}

void release(void* memory, void*) { std::free(memory); }

}  // namespace

UiContext::UiContext(float uiScale) : uiScale_(uiScale) {
    IMGUI_CHECKVERSION();
    ImGui::SetAllocatorFunctions(allocateOrThrow, release, nullptr);
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini next to wherever the program runs
    io.LogFilename = nullptr;
    // Our renderer honours ImDrawCmd::VtxOffset (glDrawElementsBaseVertex), so
    // ImGui may split lists past 65,536 vertices instead of overflowing its
    // 16-bit indices (a 40 kB caption used to abort).
    io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;

    fonts_.body = addFont("DejaVuSans.ttf", kBodyFontPixels * uiScale);
    fonts_.heading = addFont("DejaVuSans-Bold.ttf", kHeadingFontPixels * uiScale);
    fonts_.mono = addFont("DejaVuSansMono.ttf", kBodyFontPixels * uiScale);
    // DejaVu Sans Mono lacks a few symbols (ᵀ): take them from DejaVu Sans.
    addFont("DejaVuSans.ttf", kBodyFontPixels * uiScale, true);
    io.FontDefault = fonts_.body;
    io.Fonts->Build();

    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 6.0f;
    style.FrameRounding = 4.0f;
    style.WindowBorderSize = 0.0f;
    const glm::vec4 panel = panelColor();
    style.Colors[ImGuiCol_WindowBg] = ImVec4(panel.r, panel.g, panel.b, 0.96f);
    style.ScaleAllSizes(uiScale);
}

UiContext::~UiContext() { ImGui::DestroyContext(); }

void UiContext::fontAtlas(unsigned char** pixels, int* width, int* height) const {
    ImGui::GetIO().Fonts->GetTexDataAsRGBA32(pixels, width, height);
}

}  // namespace gimbal
