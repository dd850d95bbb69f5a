#include "core/matrix.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/angles.h"
#include "core/quaternion.h"

namespace gimbal {

namespace {

template <class Mat>
Mat gramSchmidtImpl(const Mat& m) {
    auto x = glm::normalize(m[0]);
    auto y = m[1] - glm::dot(m[1], x) * x;
    y = glm::normalize(y);
    return Mat(x, y, glm::cross(x, y));
}

}  // namespace

double orthogonalityError(const glm::dmat3& m) {
    const glm::dmat3 d = glm::transpose(m) * m - glm::dmat3(1.0);
    double sum = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) sum += d[c][r] * d[c][r];
    return std::sqrt(sum);
}

double maxOrthogonalityError(const glm::dmat3& m) {
    const glm::dmat3 d = glm::transpose(m) * m - glm::dmat3(1.0);
    double worst = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) worst = std::fmax(worst, std::abs(d[c][r]));
    return worst;
}

bool isFinite(const glm::dmat3& m) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

Result<glm::dmat3> asRotation(const glm::dmat3& m, double tolerance) {
    if (!isFinite(m)) return Result<glm::dmat3>::failure("matrix has a non-finite entry");
    const double err = maxOrthogonalityError(m);
    if (!(err <= tolerance)) {
        std::ostringstream msg;
        msg << "matrix is not a rotation: max |(MᵀM − I)ij| = " << err << " exceeds the tolerance " << tolerance;
        return Result<glm::dmat3>::failure(msg.str());
    }
    if (glm::determinant(m) < 0.0)
        return Result<glm::dmat3>::failure("matrix is a reflection (det < 0), not a rotation");
    // Near an orthonormal matrix, the normalised quaternion of Shepperd's
    // method is a rotation within O(err) of it; its matrix is exact.
    return Result<glm::dmat3>::success(quatToMatrix(matrixToQuat(m)));
}

ColumnShape columnShape(const glm::dmat3& m) {
    ColumnShape shape;
    for (int c = 0; c < 3; ++c) shape.lengths[c] = glm::length(m[c]);
    double worst = -1.0;
    for (const auto& [a, b] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}}) {
        const double product = shape.lengths[a] * shape.lengths[b];
        const double cosine = product > 0.0 ? std::clamp(glm::dot(m[a], m[b]) / product, -1.0, 1.0) : 0.0;
        if (std::abs(cosine) <= worst) continue;
        worst = std::abs(cosine);
        shape.first = a;
        shape.second = b;
        shape.cosine = cosine;
    }
    shape.angleDeg = radToDeg(std::acos(shape.cosine));
    return shape;
}

glm::dmat3 gramSchmidt(const glm::dmat3& m) { return gramSchmidtImpl(m); }
glm::mat3 gramSchmidt(const glm::mat3& m) { return gramSchmidtImpl(m); }

glm::dmat3 matrixLerp(const glm::dmat3& m0, const glm::dmat3& m1, double t) { return (1.0 - t) * m0 + t * m1; }

}  // namespace gimbal
