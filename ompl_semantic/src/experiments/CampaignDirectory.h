#pragma once
// Internal to the campaign rooms (src/experiments): which campaign a directory holds (DIR/campaign.json), so that
// runs are resumed or merged only into a directory of the same campaign.

#include <filesystem>
#include <string>

#include "RunRecord.h"
#include "ompl_semantic/experiments/Campaign.h"

namespace ompl_semantic::campaign
{
    /** \brief The parts of a campaign that decide its runs (and the paths it was loaded from, which may differ
        between the machines of one campaign); two directories may be resumed or merged only if equal. */
    json fingerprint(const Campaign &c, unsigned runs, double time);

    /** \brief The keys in which two fingerprints differ, comma-separated; empty if none (paths are not compared). */
    std::string differences(const json &a, const json &b);

    /** \brief Makes \a out the directory of the campaign \a fp (creating it), and writes its campaign.json.
        \throws InputError if it holds runs of another campaign, or finished runs and \a resume is false. */
    void claimForRuns(const std::filesystem::path &out, const json &fp, bool resume);

    /** \brief The scene as summary.md names it: as the campaign file named it, or, in a directory written before
        campaign.json kept that, relative to the campaign file: never the absolute path it was loaded from. */
    std::string sceneAsNamed(const json &fp);
} // namespace ompl_semantic::campaign
