#include "app/input_queue.h"

#include <algorithm>
#include <utility>

namespace gimbal {

namespace {

// Whether the event sets the down state of a key or a button, which ImGui
// holds once per frame.
bool changesState(const InputEvent& event) {
    return (event.kind == InputEvent::Kind::Key || event.kind == InputEvent::Kind::MouseButton) &&
           event.action != InputAction::Repeat;
}

bool sameControl(const InputEvent& a, const InputEvent& b) { return a.kind == b.kind && a.code == b.code; }

}  // namespace

InputEvent InputEvent::key(int key, int scancode, InputAction action, int mods, bool modifier) {
    InputEvent event;
    event.kind = Kind::Key;
    event.code = key;
    event.modifier = modifier;
    event.scancode = scancode;
    event.action = action;
    event.mods = mods;
    return event;
}

InputEvent InputEvent::character(unsigned int codepoint) {
    InputEvent event;
    event.kind = Kind::Char;
    event.codepoint = codepoint;
    return event;
}

InputEvent InputEvent::mouseButton(int button, InputAction action, int mods, double x, double y) {
    InputEvent event;
    event.kind = Kind::MouseButton;
    event.code = button;
    event.action = action;
    event.mods = mods;
    event.x = x;
    event.y = y;
    return event;
}

InputEvent InputEvent::scroll(double dx, double dy) {
    InputEvent event;
    event.kind = Kind::Scroll;
    event.dx = dx;
    event.dy = dy;
    return event;
}

std::vector<InputEvent> InputQueue::takeFrame() {
    std::vector<InputEvent> frame;
    std::vector<InputEvent> changed;  // the keys and buttons this frame already pressed or released
    while (!events_.empty()) {
        const InputEvent& next = events_.front();
        // A modifier takes a frame of its own, before the key it modifies
        // and after it: measured with ImGui 1.86, Ctrl pressed (or released)
        // in the frame of the A it goes with left Ctrl+A unseen by a text field.
        const bool modifier = next.kind == InputEvent::Kind::Key && next.modifier && changesState(next);
        if (modifier && !frame.empty()) break;
        if (changesState(next)) {
            const bool again = std::any_of(changed.begin(), changed.end(),
                                           [&](const InputEvent& done) { return sameControl(done, next); });
            if (again) break;
            changed.push_back(next);
        }
        const bool press = next.kind == InputEvent::Kind::MouseButton && next.action == InputAction::Press;
        frame.push_back(std::move(events_.front()));
        events_.pop_front();
        // What a click activates (a typed entry, the File field) decides where
        // the next keys go, so they wait for the frame after it.
        if (press || modifier) break;
    }
    return frame;
}

}  // namespace gimbal
