// The window's input queue (src/app/input_queue.h): ImGui 1.86 holds one
// down state per key and button per frame, so every press a lecturer makes
// must reach it in a frame of its own, in order, however fast the keys come.
#include "app/input_queue.h"

#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <map>
#include <string>

namespace gimbal {
namespace {

// Keys as a typist (or xdotool type) sends them: press, its character, release.
void type(InputQueue& queue, const std::string& text) {
    for (const char c : text) {
        const int key = c == '\n'              ? GLFW_KEY_ENTER
                        : c >= '0' && c <= '9' ? GLFW_KEY_0 + (c - '0')
                                               : GLFW_KEY_A + (c - 'a');
        queue.push(InputEvent::key(key, 0, InputAction::Press, 0));
        if (c != '\n') queue.push(InputEvent::character(static_cast<unsigned int>(c)));
        queue.push(InputEvent::key(key, 0, InputAction::Release, 0));
    }
}

// What ImGui 1.86 sees: the down state of each key at the end of a frame's
// events, and a press when a key is down in a frame and was up in the one
// before (IsKeyPressed). Characters are queued inside ImGui and kept in order.
struct SeenByImGui {
    std::map<int, int> presses;  // key → presses seen
    std::string characters;
    int frames = 0;

    void frame(const std::vector<InputEvent>& events) {
        std::map<int, bool> now = down_;
        for (const InputEvent& event : events) {
            if (event.kind == InputEvent::Kind::Key && event.action != InputAction::Repeat)
                now[event.code] = event.action == InputAction::Press;
            if (event.kind == InputEvent::Kind::Char) characters += static_cast<char>(event.codepoint);
        }
        for (const auto& [key, isDown] : now)
            if (isDown && !down_[key]) ++presses[key];
        down_ = now;
        ++frames;
    }

private:
    std::map<int, bool> down_;
};

SeenByImGui drain(InputQueue& queue) {
    SeenByImGui seen;
    while (!queue.empty()) seen.frame(queue.takeFrame());
    return seen;
}

TEST(InputQueue, EnterAfterATypedValueIsSeenEvenWhenEverythingCameInOneFrame) {
    // Everything handed over at once (what the backend did): Enter, 4 and 2
    // were pressed and released between two frames and never seen.
    {
        InputQueue queue;
        type(queue, "42\n");
        SeenByImGui seen;
        seen.frame({});
        std::vector<InputEvent> all;
        while (!queue.empty())
            for (const InputEvent& event : queue.takeFrame()) all.push_back(event);
        seen.frame(all);
        EXPECT_EQ(seen.presses[GLFW_KEY_ENTER], 0) << "the defect the queue answers";
    }
    InputQueue queue;
    type(queue, "42\n");
    const SeenByImGui seen = drain(queue);
    EXPECT_EQ(seen.presses.at(GLFW_KEY_4), 1);
    EXPECT_EQ(seen.presses.at(GLFW_KEY_2), 1);
    EXPECT_EQ(seen.presses.at(GLFW_KEY_ENTER), 1);
    EXPECT_EQ(seen.characters, "42");
    // One frame per change of a key, no more: the release of one key and
    // the press of the next share a frame.
    EXPECT_EQ(seen.frames, 4);
}

// Ctrl+A as xdotool sends it, 12 ms apart: Ctrl down, A down, Ctrl up, A up.
void ctrlA(InputQueue& queue) {
    queue.push(InputEvent::key(GLFW_KEY_LEFT_CONTROL, 0, InputAction::Press, 0, true));
    queue.push(InputEvent::key(GLFW_KEY_A, 0, InputAction::Press, GLFW_MOD_CONTROL));
    queue.push(InputEvent::key(GLFW_KEY_LEFT_CONTROL, 0, InputAction::Release, GLFW_MOD_CONTROL, true));
    queue.push(InputEvent::key(GLFW_KEY_A, 0, InputAction::Release, 0));
}

TEST(InputQueue, QuickBackspacesAndCtrlAEachGetTheirFrame) {
    InputQueue queue;
    for (int i = 0; i < 3; ++i) {
        queue.push(InputEvent::key(GLFW_KEY_BACKSPACE, 0, InputAction::Press, 0));
        queue.push(InputEvent::key(GLFW_KEY_BACKSPACE, 0, InputAction::Release, 0));
    }
    ctrlA(queue);
    const SeenByImGui seen = drain(queue);
    EXPECT_EQ(seen.presses.at(GLFW_KEY_BACKSPACE), 3);
    EXPECT_EQ(seen.presses.at(GLFW_KEY_A), 1);
}

TEST(InputQueue, CtrlChangesInAFrameOfItsOwnAroundTheKeyItModifies) {
    InputQueue queue;
    ctrlA(queue);
    const std::vector<InputEvent> ctrlDown = queue.takeFrame();
    ASSERT_EQ(ctrlDown.size(), 1u);
    EXPECT_EQ(ctrlDown[0].code, GLFW_KEY_LEFT_CONTROL);
    // A, with Ctrl already down in the frame before: a text field sees Ctrl+A.
    const std::vector<InputEvent> a = queue.takeFrame();
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(a[0].code, GLFW_KEY_A);
    EXPECT_EQ(a[0].action, InputAction::Press);
    const std::vector<InputEvent> ctrlUp = queue.takeFrame();
    ASSERT_EQ(ctrlUp.size(), 1u);
    EXPECT_EQ(ctrlUp[0].code, GLFW_KEY_LEFT_CONTROL);
    EXPECT_EQ(ctrlUp[0].action, InputAction::Release);
    EXPECT_EQ(queue.takeFrame().size(), 1u);  // A's release
    EXPECT_TRUE(queue.empty());
}

TEST(InputQueue, ARepeatCharactersAndTheWheelNeverHoldAFrameUp) {
    InputQueue queue;
    queue.push(InputEvent::key(GLFW_KEY_Q, 0, InputAction::Press, 0));
    queue.push(InputEvent::key(GLFW_KEY_Q, 0, InputAction::Repeat, 0));
    queue.push(InputEvent::key(GLFW_KEY_Q, 0, InputAction::Repeat, 0));
    queue.push(InputEvent::character('q'));
    queue.push(InputEvent::scroll(0.0, 1.0));
    queue.push(InputEvent::scroll(0.0, 1.0));
    EXPECT_EQ(queue.takeFrame().size(), 6u);
    EXPECT_TRUE(queue.empty());
}

TEST(InputQueue, AClickEndsItsFrameSoTheKeysAfterItGoWhereItSent) {
    // Ctrl+click a slider and type at once: the click opens the entry in its
    // frame, the digit comes in the next one.
    InputQueue queue;
    queue.push(InputEvent::key(GLFW_KEY_LEFT_CONTROL, 0, InputAction::Press, 0, true));
    queue.push(InputEvent::mouseButton(GLFW_MOUSE_BUTTON_LEFT, InputAction::Press, GLFW_MOD_CONTROL));
    queue.push(InputEvent::mouseButton(GLFW_MOUSE_BUTTON_LEFT, InputAction::Release, GLFW_MOD_CONTROL));
    type(queue, "4");
    EXPECT_EQ(queue.takeFrame().size(), 1u);  // Ctrl
    const std::vector<InputEvent> first = queue.takeFrame();
    ASSERT_EQ(first.size(), 1u);
    EXPECT_EQ(first.back().kind, InputEvent::Kind::MouseButton);
    // The release, then the digit's press and character; its release ends it.
    const std::vector<InputEvent> second = queue.takeFrame();
    ASSERT_EQ(second.size(), 3u);
    EXPECT_EQ(second[0].kind, InputEvent::Kind::MouseButton);
    EXPECT_EQ(second[0].action, InputAction::Release);
    EXPECT_EQ(second[1].code, GLFW_KEY_4);
    EXPECT_EQ(second[2].codepoint, static_cast<unsigned int>('4'));
    EXPECT_EQ(queue.takeFrame().size(), 1u);
    EXPECT_TRUE(queue.empty());
}

}  // namespace
}  // namespace gimbal
