// paths.h — paths that a file names inside itself (a scene's model), kept
// inside that file's folder.
//
// A scene someone sends a student must not make the program open
// /etc/shadow. A path written in a scene file is relative, has no ".."
// segment, and still lies inside the scene's folder once every symbolic link
// is followed. (glTF URIs are confined the same way by the model loader.)
// A path given on the command line is the user's own choice and is free.
#pragma once

#include "core/result.h"

#include <string>

namespace gimbal {

// "" when `relative` is a plain relative path (no "..", not absolute, no
// control characters), else why not.
std::string relativePathProblem(const std::string& relative);

// The file `relative` names inside `folder` ("" for the current one),
// checked lexically and then with every symbolic link followed.
Result<std::string> resolveInsideFolder(const std::string& folder, const std::string& relative);

}  // namespace gimbal
