// script.h — scripted input for gimbal-lab (--script FILE): the moves a
// lecturer would make, one command per line, carried out one per frame.
//
//   # a comment; blank lines are skipped
//   set beta 90            the slider to 90° (alpha, beta, gamma or α, β, γ)
//   move alpha 10          the slider by +10° from where it is
//   sequence ZXZ           one of the 24 conventions
//   axes body              the quaternion side turns about world or body axes
//   palette safe           the colours: standard or safe (colour-blind safe)
//   sync | reset           quaternion side ← Euler side | both to the identity
//   preset lock_xyz        by file name, or by number from 1 as in the panel
//   path follow on|off     follow the path between keyframes A and B, or not
//   path a 0 45 90         keyframe A (or b: B) as three Euler angles
//   path capture a         keyframe A (or b) ← the current orientation
//   path t 0.5 | path play | path pause | path interpolation nlerp
//   open FILE | drop FILE... | save FILE
//   camera YAW PITCH DISTANCE | orbit DX DY | zoom STEPS | reset-camera
//   key F1                 a shortcut, as if pressed (names as in the help)
//   screenshot OUT.png     the window with its panel, as the F12 key writes it
//   wait N                 N frames with nothing else
//   quit
//
// A file name may be written in double quotes (for spaces); relative names
// are relative to the script's folder, like a scene's model. Parsing only,
// no window: an error names the line, e.g. "moves.txt:3: unknown command".
#pragma once

#include "lab/commands.h"
#include "core/result.h"

#include <string>
#include <string_view>
#include <vector>

namespace gimbal {

// Scripts are a few lines written by hand or by a test; anything larger is a
// wrong file.
inline constexpr std::size_t kMaxScriptBytes = 1024u * 1024u;

// One command of a script, and the line it came from (without its comment),
// for messages and the orientation dump.
struct ScriptLine {
    Command command;
    std::string source;
};

// Every line is checked here (key names, presets, numbers and their ranges),
// so a script that starts runs to its end.
Result<std::vector<ScriptLine>> parseScript(std::string_view text, const std::string& sourceName,
                                            const std::string& folder);
Result<std::vector<ScriptLine>> readScriptFile(const std::string& path);

}  // namespace gimbal
