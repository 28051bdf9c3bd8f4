#pragma once
// Generated parts for the feature tests.
#include <cmath>
#include <string>
#include <vector>

#include "ompl_semantic/environment/Mesh.h"

namespace feature_test
{
    inline ompl_semantic::HoleCut cut(const std::string &name, const ompl_semantic::Section2D &s, Eigen::Vector2d at,
                                      double depth, bool through = false)
    {
        ompl_semantic::HoleCut h;
        h.name = name;
        h.section = s;
        h.center = at;
        h.depth = depth;
        h.through = through;
        return h;
    }

    inline double angleDeg(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
    {
        return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
    }

    /** Difference of two angles modulo a period, in [0, period / 2]. */
    inline double periodicDiff(double a, double b, double period)
    {
        double d = std::fmod(std::abs(a - b), period);
        return std::min(d, period - d);
    }

    inline std::string sharedDir() { return OMPL_SEMANTIC_SHARED_DIR; }
}  // namespace feature_test
