#pragma once

#include <string>

namespace ompl_semantic
{
    /** \brief The action in words, as the reports print it: "insert O3 into O1", "extract O3 from O1", "put O5 into
        TRAY_S", "move bar to its goal pose" (or "to REFERENCE"), "mount gear onto shaft". */
    std::string describeAction(const std::string &identity, const std::string &object, const std::string &reference);
}  // namespace ompl_semantic
