// input_queue.h — the window's input events, held until a frame can show them.
//
// ImGui 1.86 keeps one state per key and mouse button per frame
// (io.KeysDown, io.MouseDown), and its GLFW backend writes that state
// straight from the callbacks. A press and its release inside one frame (a
// typist's or xdotool's keys come about 12 ms apart, a 60 Hz frame lasts
// 16.7 ms) leave no trace: Enter after a typed value was lost and the entry
// stayed open, quick Backspaces and Ctrl+A in the File field were dropped.
// So the callbacks queue every event here, and before each frame the window
// takes the events one frame can show: in order, up to the first one that
// would change a key or a button already changed in that frame, and never
// past a mouse button's press (what the click activates decides where the
// next keys go). A modifier key (Shift, Ctrl, Alt, Super) has a frame of its
// own: ImGui 1.86 did not see Ctrl+A in a text field when Ctrl changed in
// the frame of the A. Characters, key repeats and the wheel add up inside ImGui
// and never end a frame's batch. The window keeps drawing frames until the
// queue is empty.
//
// Key and button codes are GLFW's, but nothing here includes GLFW, so the
// tests drive the queue directly.
#pragma once

#include <cstddef>
#include <deque>
#include <vector>

namespace gimbal {

enum class InputAction { Press, Release, Repeat };

struct InputEvent {
    enum class Kind { Key, Char, MouseButton, Scroll };
    Kind kind = Kind::Key;
    int code = 0;  // Key: the GLFW key; MouseButton: the GLFW button
    int scancode = 0;
    InputAction action = InputAction::Press;
    int mods = 0;
    bool modifier = false;  // Key: Shift, Ctrl, Alt or Super itself
    unsigned int codepoint = 0;  // Char
    double dx = 0.0;  // Scroll
    double dy = 0.0;
    // MouseButton: where the pointer was when the button changed, in window
    // coordinates. ImGui 1.86's backend reads the pointer when a frame
    // starts, and by the time a queued click is shown the pointer may be on
    // the next control (at 60-100 ms a frame under a sanitizer, a Ctrl+click
    // on β was taken on γ).
    double x = 0.0;
    double y = 0.0;

    static InputEvent key(int key, int scancode, InputAction action, int mods, bool modifier = false);
    static InputEvent character(unsigned int codepoint);
    static InputEvent mouseButton(int button, InputAction action, int mods, double x = 0.0, double y = 0.0);
    static InputEvent scroll(double dx, double dy);
};

class InputQueue {
public:
    void push(const InputEvent& event) { events_.push_back(event); }
    bool empty() const { return events_.empty(); }
    std::size_t size() const { return events_.size(); }
    // Forgets every event (the ImGui context they were meant for is gone).
    void clear() { events_.clear(); }

    // The events of the next frame, oldest first: every event up to the
    // first press or release of a key or button that this batch already
    // pressed or released, and at most one mouse button press, its last; a
    // modifier key's press or release alone.
    // Never empty while the queue is not.
    std::vector<InputEvent> takeFrame();

private:
    std::deque<InputEvent> events_;
};

}  // namespace gimbal
