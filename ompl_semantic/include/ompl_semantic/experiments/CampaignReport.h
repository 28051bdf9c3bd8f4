#pragma once

#include <string>

namespace ompl_semantic
{
    /** \brief From the runs in \a dir: the OMPL .log per action, results.db by ompl_benchmark_statistics,
        summary.md (with the oracle, each planner's speed-up over G and over the best stock planner, and the
        time-limit overshoot), time.png, samples.png, clearance.png, and for the first solved run of each planner
        its path and an OBJ of the scene with the object drawn along it. Every file is written, then renamed.
        summary.md names the scene as the campaign file does, never by the absolute path it was loaded from.
        Returns the text of summary.md. \throws InputError if \a dir is not a campaign directory. */
    std::string writeCampaignReport(const std::string &dir);
} // namespace ompl_semantic
