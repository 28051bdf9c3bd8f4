#include "ompl_semantic/experiments/CampaignReport.h"

#include <cmath>
#include <sstream>

#include <ompl/base/spaces/SE3StateSpace.h>

#include "ActionReport.h"
#include "ompl_semantic/experiments/AtomicFile.h"
#include "CampaignDatabase.h"
#include "CampaignDirectory.h"
#include "CampaignPlots.h"
#include "ompl_semantic/environment/InputError.h"

namespace ompl_semantic
{
    namespace fs = std::filesystem;
    using campaign::json;

    namespace
    {
        /** The top of summary.md: the campaign, its scene as the campaign file names it, its limits, and what is
            missing. */
        std::string summaryHeading(const json &fp, const campaign::ReportParts &parts)
        {
            const unsigned runs = fp.at("runs").get<unsigned>();
            std::ostringstream summary;
            const std::size_t expected = fp.at("actions").size() * fp.at("planners").size() * runs;
            summary << "# Campaign " << fs::path(fp.at("campaign_file").get<std::string>()).filename().string()
                    << "\n\n"
                    << "Scene `" << campaign::sceneAsNamed(fp) << "` (as the campaign file names it), " << runs
                    << " runs per planner, time limit " << fp.at("time").get<double>() << " s, base seed "
                    << fp.at("seed") << ". Times of unsolved runs are counted at the limit; a ratio marked ≥ "
                    << "is a lower bound (its reference solved at most half its runs). Every run's seed is in "
                    << "runs/ACTION/PLANNER/RUN.json and in the `seed` column of the database's runs table.\n";
            if (parts.present < expected)
            {
                summary << "\n**Incomplete: " << parts.present << " of " << expected << " runs.** Missing:";
                for (std::size_t i = 0; i < parts.missing.size() && i < 12; ++i)
                    summary << (i ? "," : "") << " " << parts.missing[i];
                if (parts.missing.size() > 12)
                    summary << " and " << parts.missing.size() - 12 << " more";
                summary << ". `bench --resume` with the same --out completes it; `merge` combines shards.\n";
            }
            return summary.str();
        }

        /** The database and the plots, and the line of summary.md that says where they are (or why not). */
        std::string databaseAndPlots(const fs::path &dir, const campaign::ReportParts &parts)
        {
            if (parts.logs.empty())
                return "";
            campaign::writeAtomically(dir / "clearance.json", parts.clearance.dump() + "\n");
            if (!campaign::writeDatabase(dir, parts.logs))
                return "\n(ompl_benchmark_statistics failed: see statistics.txt)\n";
            if (!campaign::drawPlots(dir))
                return "\n(plotting failed: see statistics.txt)\n";
            return std::string("\nPlots: time.png, samples.png") +
                   (fs::exists(dir / "clearance.png") ? ", clearance.png" : "") +
                   ". Database: results.db (Planner Arena opens it).\n";
        }
    } // namespace

    std::string writeCampaignReport(const std::string &dirName)
    {
        const fs::path dir(dirName);
        const fs::path meta = dir / "campaign.json";
        if (!fs::exists(meta))
            throw InputError({dirName}, "not a campaign directory (no campaign.json)");
        const json fp = campaign::readJson(meta);

        // Model and knowledge, built once per campaign (phases.json, absent in directories of older binaries).
        double modelTime = std::nan(""), knowledgeTime = std::nan("");
        if (fs::exists(dir / "phases.json"))
        {
            const json ph = campaign::readJson(dir / "phases.json");
            modelTime = ph.value("model", std::nan(""));
            knowledgeTime = ph.value("knowledge", std::nan(""));
        }
        ompl::geometric::SimpleSetup logSetup(std::make_shared<ompl::base::SE3StateSpace>());
        campaign::TrajectoryWriter trajectories(dir, fp.at("scene").get<std::string>());
        const campaign::ReportContext ctx{dir, fp, modelTime, knowledgeTime, &logSetup, &trajectories};
        campaign::ReportParts parts;
        for (const auto &action : fp.at("actions"))
            campaign::reportAction(ctx, action, parts);

        const std::string text = summaryHeading(fp, parts) + parts.body + databaseAndPlots(dir, parts);
        campaign::writeAtomically(dir / "summary.md", text);
        return text;
    }
} // namespace ompl_semantic
