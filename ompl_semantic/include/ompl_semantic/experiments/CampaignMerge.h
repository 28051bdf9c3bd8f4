#pragma once

#include <string>
#include <vector>

namespace ompl_semantic
{
    /** \brief Combines the run directories of shards (or of separate sessions) of one campaign into \a out and
        writes its report. \throws InputError if they belong to different campaigns or disagree on a run. */
    std::string mergeCampaigns(const std::vector<std::string> &dirs, const std::string &out);
} // namespace ompl_semantic
