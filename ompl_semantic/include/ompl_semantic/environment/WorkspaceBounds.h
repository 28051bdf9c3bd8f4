#pragma once
// Whether a box lies in the workspace, within a tolerance, and if not, by how much on which axis: the one test
// behind "lies (partly) outside the workspace" for bodies, places and move goals.

#include <optional>
#include <string>

#include <Eigen/Geometry>

namespace ompl_semantic
{
    /** \brief How far a box may reach past the workspace and still count as inside it: 1 nm, far above the
        rounding of a rotated pose (a face on the boundary lands about 1e-12 m on either side of it) and far below
        any clearance the planner resolves. */
    constexpr double kWorkspaceTolerance = 1e-9;

    /** \brief Nothing if \a box lies in \a workspace within kWorkspaceTolerance; else where it reaches out the
        farthest, as "by 12.3 mm beyond z = 0.25" (the axis, the side's coordinate and the distance). */
    std::optional<std::string> outsideWorkspace(const Eigen::AlignedBox3d &workspace, const Eigen::AlignedBox3d &box);
}  // namespace ompl_semantic
