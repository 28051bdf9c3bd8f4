#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ompl_semantic/environment/InputError.h"
#include "ompl_semantic/experiments/CampaignPlanner.h"
#include "ompl_semantic/query/Experiment.h"

namespace ompl_semantic
{
    /** \brief An experiment file with a 'campaign' section: runs, limits, seed and planners. Running it is
        runCampaign (CampaignRunner.h); its report, writeCampaignReport (CampaignReport.h); combining shards,
        mergeCampaigns (CampaignMerge.h). */
    struct Campaign
    {
        Experiment experiment;
        /** The scene as the campaign file names it (experiment.scenePath is resolved against the file's
            directory): what the report prints, so that it names no path of the machine that ran it. */
        std::string sceneAsNamed;
        std::vector<CampaignPlanner> planners;
        unsigned runs = 10;
        double time = 60.0;
        double memory = 4096.0; ///< MB
        std::uint32_t seed = 1;
        /** \brief What one run is (`unit`): each action alone on the scene as the file gives it (`action`, the
            default), or the whole task, its actions in order on the scene each one changes (`task`, run by
            tasks::runTaskCampaign). */
        bool wholeTask = false;
    };

    /** \brief Loads a campaign file and checks every planner and parameter against the real planners.
        \throws InputError with file:line:col. */
    Campaign loadCampaign(const std::string &path);
} // namespace ompl_semantic
