// optimiser_frame.h — the optimiser lab (LessonKind::Optimiser) as a picture,
// worked out without GL.
//
// Both optimisers of core/optimiser.h run on the scene's preset ("lock" or
// "harmless") with the same step rule: on the left the descent over the
// three Euler angles, drawn in its gimbal at the angles of the iteration
// shown (so the rings fall together as it nears the lock), with the Euler
// Jacobian's singular values and condition number; on the right the descent
// on the rotation itself (a tangent step applied to the quaternion). Each
// view draws its sword tip's path over the iterations so far on a faint
// sphere, with the target marked; frame.lesson.area is where the overlay
// plots both errors against the iteration (log scale). A run that has
// converged stays at its last iteration.
// Depends on the core and the scene.
#pragma once

#include "core/optimiser.h"
#include "scene/scene.h"

#include <glm/vec3.hpp>

#include <memory>
#include <string>
#include <vector>

namespace gimbal {

struct FrameDescription;

struct OptimiserLesson {
    std::string preset;
    bool gaussNewton = false;
    int iteration = 0;  // as asked (scene.lesson.optimiserIteration)
    std::vector<double> eulerErrorRad;  // per iteration, the start first
    std::vector<double> tangentErrorRad;
    bool eulerConverged = false;
    bool tangentConverged = false;
    int eulerShown = 0;  // the iteration each view shows
    int tangentShown = 0;
    glm::dvec3 singularValues{1.0};  // of the Euler Jacobian at eulerShown, largest first
    double conditionNumber = 1.0;
};

// Both runs of the lesson's preset and method, worked out once per pair.
// Both optimisers' runs for a preset and method, and which ones they are.
struct OptimiserRuns {
    std::string preset;
    bool gaussNewton = false;
    OptimiserComparison comparison;

    bool matches(const LessonState& lesson) const {
        return preset == lesson.optimiserPreset && gaussNewton == lesson.optimiserGaussNewton;
    }
};

// The lesson's runs: the kept ones (LessonState::optimiserRuns) while they
// match it, else run now (a few milliseconds each; deterministic).
std::shared_ptr<const OptimiserRuns> optimiserRuns(const LessonState& lesson);
// The preset's problem; the first preset for an unknown name (the scene
// reader refuses those).
const OptimiserProblem& optimiserProblem(const LessonState& lesson);

// What the two views show at the lesson's iteration.
glm::dvec3 optimiserEulerDeg(const LessonState& lesson);
glm::dmat3 optimiserQuatRotation(const LessonState& lesson);

OptimiserLesson describeOptimiserLesson(const LessonState& lesson);
// Headings, readouts, tip paths and the target in both views, and the plot's
// area (called by applyLesson).
void adaptOptimiser(const Scene& scene, const OptimiserLesson& lesson, FrameDescription& frame);

}  // namespace gimbal
