#include "ompl_semantic/experiments/CampaignMerge.h"

#include <filesystem>

#include "ompl_semantic/experiments/AtomicFile.h"
#include "CampaignDirectory.h"
#include "ompl_semantic/experiments/DirectoryLock.h"
#include "RunRecord.h"
#include "ompl_semantic/environment/InputError.h"
#include "ompl_semantic/experiments/CampaignReport.h"

namespace ompl_semantic
{
    namespace fs = std::filesystem;
    using campaign::json;

    namespace
    {
        /** The fingerprint the directories \a dirs share (that of the first), and that \a out, if it is a campaign
            directory already, shares. \throws InputError naming the one that differs, and in what. */
        json sharedFingerprint(const std::vector<std::string> &dirs, const fs::path &out)
        {
            json fp;
            for (const auto &d : dirs)
            {
                const fs::path meta = fs::path(d) / "campaign.json";
                if (!fs::exists(meta))
                    throw InputError(
                        {d}, "not a campaign directory (no campaign.json): give the --out directories of `bench`");
                const json j = campaign::readJson(meta);
                if (fp.is_null())
                    fp = j;
                else if (const std::string diff = campaign::differences(fp, j); !diff.empty())
                    throw InputError({meta.string()}, "belongs to another campaign than " +
                                                          (fs::path(dirs.front()) / "campaign.json").string() +
                                                          " (they differ in " + diff + ")");
            }
            if (fs::exists(out / "campaign.json"))
                if (const std::string diff = campaign::differences(campaign::readJson(out / "campaign.json"), fp);
                    !diff.empty())
                    throw InputError({(out / "campaign.json").string()},
                                     "belongs to another campaign (it differs in " + diff + ")");
            return fp;
        }

        /** Copies the oracle files \a out lacks, and the run records; a run both hold must have the same seed (the
            same run, done twice by a shard rerun: the first is kept). \throws InputError if the seeds differ. */
        void copyRuns(const fs::path &dir, const fs::path &out)
        {
            if (fs::is_directory(dir / "oracle"))
                for (const auto &e : fs::directory_iterator(dir / "oracle"))
                    if (e.path().extension() == ".json" && !fs::exists(out / "oracle" / e.path().filename()))
                        campaign::writeAtomically(out / "oracle" / e.path().filename(), campaign::readText(e.path()));
            if (!fs::is_directory(dir / "runs"))
                return;
            for (const auto &e : fs::recursive_directory_iterator(dir / "runs"))
            {
                if (!e.is_regular_file() || e.path().extension() != ".json")
                    continue;
                const fs::path target = out / fs::relative(e.path(), dir);
                const std::string text = campaign::readText(e.path());
                const json b = campaign::readRunRecord(e.path());  // a damaged record is named before it is copied
                if (fs::exists(target))
                {
                    const json a = campaign::readRunRecord(target);
                    if (a.value("seed", 0u) != b.value("seed", 0u))
                        throw InputError({e.path().string()},
                                         "disagrees with " + target.string() + " on the seed of the run");
                    continue;
                }
                fs::create_directories(target.parent_path());
                campaign::writeAtomically(target, text);
            }
        }
    } // namespace

    std::string mergeCampaigns(const std::vector<std::string> &dirs, const std::string &outDir)
    {
        const fs::path out(outDir);
        const campaign::DirectoryLock lock(out);
        const json fp = sharedFingerprint(dirs, out);
        fs::create_directories(out / "runs");
        fs::create_directories(out / "oracle");
        campaign::writeAtomically(out / "campaign.json", fp.dump(2) + "\n");
        for (const auto &d : dirs)
            if (!fs::equivalent(fs::path(d), out))
                copyRuns(fs::path(d), out);
        return writeCampaignReport(outDir);
    }
} // namespace ompl_semantic
