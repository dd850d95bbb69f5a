#include "app/keys.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <string>

namespace gimbal {

namespace {

Command nudge(int slider, double deltaDeg) { return cmd::NudgeSlider{slider, deltaDeg, false}; }

struct NamedKey {
    const char* name;
    int key;
};

constexpr NamedKey kNamedKeys[] = {
    {"F1", GLFW_KEY_F1},
    {"F11", GLFW_KEY_F11},
    {"F12", GLFW_KEY_F12},
    {"Escape", GLFW_KEY_ESCAPE},
    {"Esc", GLFW_KEY_ESCAPE},
    {"Space", GLFW_KEY_SPACE},
    {"Backspace", GLFW_KEY_BACKSPACE},
    {"Tab", GLFW_KEY_TAB},
    {"Home", GLFW_KEY_HOME},
    {"PageUp", GLFW_KEY_PAGE_UP},
    {"PageDown", GLFW_KEY_PAGE_DOWN},
    {"=", GLFW_KEY_EQUAL},
    {"-", GLFW_KEY_MINUS},
    {"Left", GLFW_KEY_LEFT},
    {"Right", GLFW_KEY_RIGHT},
    {"Enter", GLFW_KEY_ENTER},
};

}  // namespace

std::optional<KeyPress> keyFromName(std::string_view name) {
    KeyPress press;
    for (;;) {
        if (name.substr(0, 6) == "Shift+") {
            press.mods |= GLFW_MOD_SHIFT;
            name.remove_prefix(6);
        } else if (name.substr(0, 5) == "Ctrl+") {
            press.mods |= GLFW_MOD_CONTROL;
            name.remove_prefix(5);
        } else {
            break;
        }
    }
    if (name == "?") {
        if (press.mods != 0) return std::nullopt;
        press.codepoint = '?';
        return press;
    }
    for (const NamedKey& named : kNamedKeys) {
        if (name == named.name) {
            press.key = named.key;
            return press;
        }
    }
    if (name.size() == 1) {
        const char c = name[0];
        if (c >= 'A' && c <= 'Z')
            press.key = GLFW_KEY_A + (c - 'A');
        else if (c >= 'a' && c <= 'z')
            press.key = GLFW_KEY_A + (c - 'a');
        else if (c >= '0' && c <= '9')
            press.key = GLFW_KEY_0 + (c - '0');
        if (press.key >= 0) return press;
    }
    return std::nullopt;
}

std::optional<Command> commandForKey(int key, int mods, bool keyboardTaken, bool touring) {
    const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0;
    const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
    switch (key) {
        case GLFW_KEY_F1: return cmd::ToggleHelp{};
        case GLFW_KEY_F11: return cmd::ToggleFullscreen{};
        case GLFW_KEY_F12: return cmd::Screenshot{};
        case GLFW_KEY_ESCAPE: return cmd::Escape{};
        default: break;
    }
    if (ctrl) {
        switch (key) {
            case GLFW_KEY_Q: return cmd::Quit{};
            case GLFW_KEY_O: return cmd::Open{};  // the file named in the panel
            case GLFW_KEY_S: return cmd::Save{};
            case GLFW_KEY_EQUAL:
            case GLFW_KEY_KP_ADD: return cmd::ScaleUi{kUiScaleStep};
            case GLFW_KEY_MINUS:
            case GLFW_KEY_KP_SUBTRACT: return cmd::ScaleUi{1.0 / kUiScaleStep};
            default: return std::nullopt;
        }
    }
    if (keyboardTaken) return std::nullopt;
    if (touring) {
        switch (key) {
            case GLFW_KEY_PAGE_DOWN:
            case GLFW_KEY_RIGHT: return cmd::NextStep{};
            case GLFW_KEY_PAGE_UP:
            case GLFW_KEY_LEFT: return cmd::PreviousStep{};
            case GLFW_KEY_SPACE: return shift ? Command(cmd::PreviousStep{}) : Command(cmd::NextStep{});
            default: break;
        }
    }
    const double step = shift ? kFineNudgeDeg : kNudgeDeg;
    switch (key) {
        case GLFW_KEY_Q: return nudge(0, step);
        case GLFW_KEY_A: return nudge(0, -step);
        case GLFW_KEY_W: return nudge(1, step);
        case GLFW_KEY_S: return nudge(1, -step);
        case GLFW_KEY_E: return nudge(2, step);
        case GLFW_KEY_D: return nudge(2, -step);
        case GLFW_KEY_SPACE: return cmd::SyncQuatToEuler{};
        case GLFW_KEY_ENTER:
        case GLFW_KEY_KP_ENTER: return cmd::SyncQuatToEuler{};
        case GLFW_KEY_T: return cmd::ToggleTour{};
        case GLFW_KEY_BACKSPACE: return cmd::ResetOrientation{};
        case GLFW_KEY_B: return cmd::ToggleSliderAxes{};
        case GLFW_KEY_I: return cmd::ToggleFrame{};
        case GLFW_KEY_C:
        case GLFW_KEY_HOME: return cmd::ResetCamera{};
        case GLFW_KEY_TAB: return cmd::TogglePanel{};
        case GLFW_KEY_H: return cmd::ToggleCaption{};
        case GLFW_KEY_P: return cmd::Screenshot{};
        case GLFW_KEY_V: return cmd::NextPalette{};
        case GLFW_KEY_PAGE_DOWN: return cmd::NextPreset{};
        case GLFW_KEY_PAGE_UP: return cmd::PreviousPreset{};
        default: break;
    }
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9 && !shift) return cmd::Preset{key - GLFW_KEY_1};
    return std::nullopt;
}

std::optional<Command> commandForChar(unsigned int codepoint, bool keyboardTaken) {
    if (codepoint == '?' && !keyboardTaken) return cmd::ToggleHelp{};
    return std::nullopt;
}

}  // namespace gimbal
