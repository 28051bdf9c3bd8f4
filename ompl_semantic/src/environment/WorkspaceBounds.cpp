#include "ompl_semantic/environment/WorkspaceBounds.h"

#include <sstream>

namespace ompl_semantic
{
    std::optional<std::string> outsideWorkspace(const Eigen::AlignedBox3d &workspace, const Eigen::AlignedBox3d &box)
    {
        double worst = kWorkspaceTolerance;
        int axis = -1;
        bool below = false;
        for (int a = 0; a < 3; ++a)
        {
            if (const double out = workspace.min()[a] - box.min()[a]; out > worst)
            {
                worst = out;
                axis = a;
                below = true;
            }
            if (const double out = box.max()[a] - workspace.max()[a]; out > worst)
            {
                worst = out;
                axis = a;
                below = false;
            }
        }
        if (axis < 0)
            return std::nullopt;
        std::ostringstream s;
        s << "by " << worst * 1e3 << " mm " << (below ? "below " : "beyond ") << "xyz"[axis] << " = "
          << (below ? workspace.min()[axis] : workspace.max()[axis]);
        return s.str();
    }
}  // namespace ompl_semantic
