#pragma once
// Shared by the task tests: paths into the source tree and the pose of a body seated in a hole.
#include <string>

#include "ompl_semantic/environment/Environment.h"

namespace ompl_semantic_test
{
    inline std::string source(const std::string &relative)
    {
        return std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/" + relative;
    }

    /** \a body seated in hole place \a place at 70 % of the insertion depth range's reach, at the best roll. */
    inline Eigen::Isometry3d seated(const ompl_semantic::Environment &env, const std::string &body, const std::string &place)
    {
        const auto *b = env.scene().body(body);
        const auto *p = env.scene().place(place);
        const auto *c = env.clearance(body, place);
        const double depth = 0.7 * std::min(b->length, p->zMax - p->zMin);
        return env.insertedPose(*b, *p, depth, c ? c->roll : 0.0);
    }

    /** The scene of \a env with \a body at \a pose. */
    inline ompl_semantic::Scene movedScene(const ompl_semantic::Environment &env, const std::string &body,
                                           const Eigen::Isometry3d &pose)
    {
        ompl_semantic::Scene s = env.scene();
        for (auto &b : s.bodies)
            if (b.name == body)
                b.pose = pose;
        return s;
    }
}  // namespace ompl_semantic_test
