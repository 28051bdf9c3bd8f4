#pragma once
// Internal to the campaign rooms (src/experiments): DIR/time.png, samples.png and clearance.png.

#include <filesystem>

namespace ompl_semantic::campaign
{
    /** \brief Draws the plots of \a dir from its results.db and clearance.json with matplotlib (the script is
        written to plot.py beside them; its output is appended to statistics.txt): samples and time per planner,
        one panel per action, log scale (Figs. 11, 17, 18), and, when the actions differ in clearance, median time
        and success rate against clearance. Each PNG is written under a temporary name, then renamed. Returns
        false if the script failed. */
    bool drawPlots(const std::filesystem::path &dir);
} // namespace ompl_semantic::campaign
