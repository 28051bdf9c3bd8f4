#include "CampaignLog.h"

#include <sstream>

#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Time.h>

#include "ompl_semantic/experiments/AtomicFile.h"

namespace ompl_semantic::campaign
{
    namespace
    {
        /** Benchmark with its experiment data writable, so that a .log can be written from runs recorded by
            several processes, in OMPL's own format. */
        class CampaignLog : public ompl::tools::Benchmark
        {
        public:
            CampaignLog(ompl::geometric::SimpleSetup &setup, const std::string &name)
                : ompl::tools::Benchmark(setup, name)
            {
            }
            CompleteExperiment &experiment() { return exp_; }
        };
    } // namespace

    void writeActionLog(const std::filesystem::path &file, const std::string &id, const json &fp,
                        const std::vector<PlannerRuns> &rows, ompl::geometric::SimpleSetup &setup)
    {
        CampaignLog log(setup, id);
        auto &e = log.experiment();
        e.name = id;
        e.maxTime = fp.at("time").get<double>();
        e.maxMem = fp.at("memory").get<double>();
        e.runCount = fp.at("runs").get<unsigned>();
        e.seed = fp.at("seed").get<std::uint32_t>();
        e.startTime = ompl::time::now();
        e.totalDuration = 0.0;
        const json &first = rows.front().runs.front();
        e.host = first.value("host", "");
        e.cpuInfo = first.value("cpu", "");
        e.setupInfo = first.value("setup", "");
        for (const auto &pr : rows)
        {
            ompl::tools::Benchmark::PlannerExperiment pe;
            pe.name = pr.logged;
            pe.common = pr.runs.front().at("common").get<ompl::tools::Benchmark::RunProperties>();
            for (const auto &rec : pr.runs)
            {
                pe.runs.push_back(rec.at("properties").get<ompl::tools::Benchmark::RunProperties>());
                e.totalDuration += rec.value("wall", 0.0);
            }
            e.planners.push_back(std::move(pe));
        }
        std::ostringstream text;
        log.saveResultsToStream(text);
        writeAtomically(file, text.str());
    }
} // namespace ompl_semantic::campaign
