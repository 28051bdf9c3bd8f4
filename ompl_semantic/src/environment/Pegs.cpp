// The mating peg of a movable part (Peg.h): a declared or detected peg, or the body itself when it is the prism.
#include <algorithm>
#include <cmath>

#include "ompl_semantic/environment/Peg.h"
#include "ompl_semantic/environment/Scene.h"
#include "ompl_semantic/features/Slice.h"

namespace ompl_semantic
{
    Eigen::Isometry3d PegInfo::frame() const
    {
        return features::frameFromAxis(-direction, tip);
    }

    std::optional<PegInfo> matingPeg(const RigidBody &body)
    {
        if (!body.pegs.empty())
            return body.pegs.front();
        if (!body.section)
            return std::nullopt;
        // The body is the prism: its section lies in its xy plane and it leads with its pointing end. Seen from the
        // hole it enters (the peg frame: z against the pointing direction), a pointing direction of +z mirrors the
        // section, and the angle of its symmetric vector with it.
        PegInfo peg;
        peg.name = body.name;
        peg.ofWholeBody = true;
        peg.direction = body.elements.pointingDirection.value_or(-Eigen::Vector3d::UnitZ()).normalized();
        peg.tip = peg.direction * body.extentAlong(peg.direction);
        peg.symmetricVector = body.elements.symmetricVector.value_or(Eigen::Vector3d::UnitX());
        peg.section = *body.section;
        peg.rotation = std::atan2(peg.symmetricVector.y(), peg.symmetricVector.x());
        if (body.elements.pointingDirection && body.elements.pointingDirection->z() > 0)
        {
            for (auto &v : peg.section.vertices)
                v.y() = -v.y();
            std::reverse(peg.section.vertices.begin(), peg.section.vertices.end());  // keep it counter-clockwise
            peg.rotation = -peg.rotation;
        }
        peg.length = body.length;
        return peg;
    }
}  // namespace ompl_semantic
