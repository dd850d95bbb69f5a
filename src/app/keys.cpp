#include "app/keys.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <string>

namespace gimbal {

namespace {

Command make(CommandKind kind, const char* source) {
    Command c;
    c.kind = kind;
    c.source = source;
    return c;
}

Command nudge(int slider, double deltaDeg) {
    Command c = make(CommandKind::NudgeSlider, "key");
    c.slider = slider;
    c.value = deltaDeg;
    return c;
}

struct NamedKey {
    const char* name;
    int key;
};

constexpr NamedKey kNamedKeys[] = {
    {"F1", GLFW_KEY_F1},           {"F11", GLFW_KEY_F11},         {"F12", GLFW_KEY_F12},
    {"Escape", GLFW_KEY_ESCAPE},   {"Esc", GLFW_KEY_ESCAPE},      {"Space", GLFW_KEY_SPACE},
    {"Backspace", GLFW_KEY_BACKSPACE}, {"Tab", GLFW_KEY_TAB},     {"Home", GLFW_KEY_HOME},
    {"PageUp", GLFW_KEY_PAGE_UP},  {"PageDown", GLFW_KEY_PAGE_DOWN}, {"=", GLFW_KEY_EQUAL},
    {"-", GLFW_KEY_MINUS},         {"Left", GLFW_KEY_LEFT},       {"Right", GLFW_KEY_RIGHT},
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
        if (c >= 'A' && c <= 'Z') press.key = GLFW_KEY_A + (c - 'A');
        else if (c >= 'a' && c <= 'z') press.key = GLFW_KEY_A + (c - 'a');
        else if (c >= '0' && c <= '9') press.key = GLFW_KEY_0 + (c - '0');
        if (press.key >= 0) return press;
    }
    return std::nullopt;
}

std::optional<Command> commandForKey(int key, int mods, bool keyboardTaken, bool touring) {
    const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0;
    const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
    switch (key) {
        case GLFW_KEY_F1: return make(CommandKind::ToggleHelp, "F1");
        case GLFW_KEY_F11: return make(CommandKind::ToggleFullscreen, "F11");
        case GLFW_KEY_F12: return make(CommandKind::Screenshot, "F12");
        case GLFW_KEY_ESCAPE: return make(CommandKind::Escape, "Escape");
        default: break;
    }
    if (ctrl) {
        switch (key) {
            case GLFW_KEY_Q: return make(CommandKind::Quit, "Ctrl+Q");
            case GLFW_KEY_O: return make(CommandKind::Open, "Ctrl+O");  // the app fills in the panel's file
            case GLFW_KEY_S: return make(CommandKind::Save, "Ctrl+S");
            case GLFW_KEY_EQUAL:
            case GLFW_KEY_KP_ADD: {
                Command c = make(CommandKind::ScaleUi, "Ctrl+=");
                c.value = kUiScaleStep;
                return c;
            }
            case GLFW_KEY_MINUS:
            case GLFW_KEY_KP_SUBTRACT: {
                Command c = make(CommandKind::ScaleUi, "Ctrl+-");
                c.value = 1.0 / kUiScaleStep;
                return c;
            }
            default: return std::nullopt;
        }
    }
    if (keyboardTaken) return std::nullopt;
    if (touring) {
        switch (key) {
            case GLFW_KEY_PAGE_DOWN:
            case GLFW_KEY_RIGHT: return make(CommandKind::NextStep, "next step");
            case GLFW_KEY_PAGE_UP:
            case GLFW_KEY_LEFT: return make(CommandKind::PreviousStep, "previous step");
            case GLFW_KEY_SPACE: return make(shift ? CommandKind::PreviousStep : CommandKind::NextStep, "Space");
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
        case GLFW_KEY_SPACE: return make(CommandKind::SyncQuatToEuler, "Space");
        case GLFW_KEY_ENTER:
        case GLFW_KEY_KP_ENTER: return make(CommandKind::SyncQuatToEuler, "Enter");
        case GLFW_KEY_T: return make(CommandKind::ToggleTour, "T");
        case GLFW_KEY_BACKSPACE: return make(CommandKind::ResetOrientation, "Backspace");
        case GLFW_KEY_B: return make(CommandKind::ToggleSliderAxes, "B");
        case GLFW_KEY_I: return make(CommandKind::ToggleFrame, "I");
        case GLFW_KEY_C:
        case GLFW_KEY_HOME: return make(CommandKind::ResetCamera, "C");
        case GLFW_KEY_TAB: return make(CommandKind::TogglePanel, "Tab");
        case GLFW_KEY_H: return make(CommandKind::ToggleCaption, "H");
        case GLFW_KEY_P: return make(CommandKind::Screenshot, "P");
        case GLFW_KEY_PAGE_DOWN: return make(CommandKind::NextPreset, "PageDown");
        case GLFW_KEY_PAGE_UP: return make(CommandKind::PreviousPreset, "PageUp");
        default: break;
    }
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9 && !shift) {
        Command c = make(CommandKind::Preset, "digit");
        c.count = key - GLFW_KEY_1;
        return c;
    }
    return std::nullopt;
}

std::optional<Command> commandForChar(unsigned int codepoint, bool keyboardTaken) {
    if (codepoint == '?' && !keyboardTaken) return make(CommandKind::ToggleHelp, "?");
    return std::nullopt;
}

}  // namespace gimbal
