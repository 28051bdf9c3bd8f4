#include "ompl_semantic/experiments/CampaignRunner.h"

#include <chrono>
#include <cstdio>
#include <iomanip>
#include <optional>
#include <sstream>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_semantic/experiments/AtomicFile.h"
#include "CampaignDirectory.h"
#include "ompl_semantic/experiments/DirectoryLock.h"
#include "CampaignShard.h"
#include "Oracle.h"
#include "RunRecord.h"
#include "ompl_semantic/experiments/CampaignReport.h"
#include "ompl_semantic/planners/MultiLevelPlanner.h"
#include "ompl_semantic/planners/OmplQuirks.h"
#include "ompl_semantic/planners/StockPlanner.h"
#include "ompl_semantic/planners/StopRequest.h"
#include "ompl_semantic/query/QueryConstructor.h"
#include "ompl_semantic/setup/QuerySetup.h"
#include "ompl_semantic/validators/SweptMotionValidator.h"

namespace ompl_semantic
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    namespace fs = std::filesystem;
    using campaign::json;

    namespace
    {
        double secondsSince(std::chrono::steady_clock::time_point t)
        {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
        }

        /** Seeds ompl::RNG's seed generator again, so that every RNG made from here on (the planner's, its
            samplers') follows \a seed. OMPL reports this as an error once an RNG exists; here it is the point. */
        void reseed(std::uint32_t seed)
        {
            const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            ompl::RNG::setSeed(seed);
            ompl::msg::setLogLevel(level);
        }

        /** The model and the knowledge, built once per campaign process, and per action its space information and
            query constructor, made (and its oracle measured) when the action's first run comes. */
        class CampaignModel
        {
        public:
            /** Builds the model and the knowledge, timing them in out/phases.json: the phases a user waits for
                before any planner runs (the first process of a campaign writes it, shards and resumed runs keep
                it). */
            CampaignModel(const Campaign &campaign, const fs::path &out) : campaign_(campaign), out_(out)
            {
                const Experiment &exp = campaign.experiment;
                const auto m0 = std::chrono::steady_clock::now();
                env_ = Environment::load(exp.scenePath);
                const auto m1 = std::chrono::steady_clock::now();
                kb_.emplace(buildKnowledge(*env_, exp.actions, exp.knowledge));
                const auto m2 = std::chrono::steady_clock::now();
                if (!fs::exists(out / "phases.json"))
                    campaign::writeAtomically(out / "phases.json",
                                              json{{"model", std::chrono::duration<double>(m1 - m0).count()},
                                                   {"knowledge", std::chrono::duration<double>(m2 - m1).count()}}
                                                      .dump(2) +
                                                  "\n");
                actions_.resize(exp.actions.size());
            }

            const std::shared_ptr<const Environment> &environment() const { return env_; }

            /** The action's space information and query constructor (its oracle measured the first time). */
            std::pair<ob::SpaceInformationPtr, QueryConstructor *> action(std::size_t a)
            {
                Action &ctx = actions_[a];
                if (!ctx.si)
                {
                    const ActionSpec &spec = campaign_.experiment.actions[a];
                    ctx.si = makeSpaceInformation(*env_, spec.object);
                    ctx.ppqc = std::make_unique<QueryConstructor>(*env_, *kb_);
                    campaign::measureOracle(out_, spec, ctx.si, *ctx.ppqc, *env_, campaign_.seed);
                }
                return {ctx.si, ctx.ppqc.get()};
            }

        private:
            struct Action
            {
                ob::SpaceInformationPtr si;
                std::unique_ptr<QueryConstructor> ppqc;
            };
            const Campaign &campaign_;
            fs::path out_;
            std::shared_ptr<const Environment> env_;
            std::optional<datalog::KnowledgeBase> kb_;
            std::vector<Action> actions_;
        };

        /** One run, as Benchmark recorded it. */
        struct BenchmarkedRun
        {
            ompl::tools::Benchmark::CompleteExperiment data;
            ompl::tools::Benchmark::RunProperties properties;
            double wall = 0.0;
        };

        /** Runs one planner once on \a query through ompl::tools::Benchmark (one run, no simplification, no
            console file), with the campaign's own properties added to the run's. */
        BenchmarkedRun benchmarkOnce(const campaign::RunKey &key, const CampaignPlanner &p, double memory,
                                     const ob::SpaceInformationPtr &si, const PathPlanningQueryPtr &query,
                                     const std::shared_ptr<const Environment> &env, double queryTime)
        {
            // An explicit objective whose first solution satisfies it: BIT* would otherwise install one with
            // threshold 0 on the shared problem and make every later planner run to the limit. Its informed
            // sampler is bounded (see BoundedInformedPathLength: OMPL 1.5.2's BIT* loops forever without it).
            query->setOptimizationObjective(std::make_shared<BoundedInformedPathLength>(si));
            QuerySetup setup(si, query);
            ompl::tools::Benchmark bench(setup, key.action);
            ob::PlannerPtr planner = makeCampaignPlanner(p, si, env);
            if (auto ml = std::dynamic_pointer_cast<MultiLevelPlanner>(planner))
                ml->setTimeLimit(key.timeLimit);
            else if (auto stock = std::dynamic_pointer_cast<StockPlanner>(planner))
                stock->setTimeLimit(key.timeLimit);
            bench.addPlanner(planner);
            ompl::tools::Benchmark::Request req(key.timeLimit, memory, 1);
            req.displayProgress = false;
            req.saveConsoleOutput = false;
            req.simplify = false;
            // OMPL's Benchmark stops the planner once the process's resident set has grown by `memory` MB since
            // benchmark() began, and records the resident set at the end as "memory REAL"; the growth is judged
            // from the resident set at the start, recorded here.
            const double memoryAtStart =
                static_cast<double>(ompl::machine::getProcessMemoryUsage()) / (1024.0 * 1024.0);
            const auto w0 = std::chrono::steady_clock::now();
            bench.benchmark(req);
            BenchmarkedRun run;
            run.wall = secondsSince(w0);
            run.data = bench.getRecordedExperimentData();
            run.properties = run.data.planners.at(0).runs.at(0);
            run.properties["seed INTEGER"] = std::to_string(key.seed);
            run.properties["run INTEGER"] = std::to_string(key.run);
            run.properties["memory at start REAL"] = std::to_string(memoryAtStart);
            run.properties["query time REAL"] = std::to_string(queryTime);
            return run;
        }

        /** The record of a benchmarked run. A solved path is judged again, independently of the validator that
            found it (as `plan` does): the discrete, conservative validator at ten times the resolution. A path
            that fails is not solved. */
        json judgedRecord(const campaign::RunKey &key, BenchmarkedRun &run, const PathPlanningQuery &query,
                          const Environment &env, const std::string &object)
        {
            if (!query.hasExactSolution())
                return campaign::makeRunRecord(key, run.data, run.properties, run.wall, nullptr, "");
            const auto &path = *query.getSolutionPath()->as<og::PathGeometric>();
            const PathRevalidation revalidation = revalidatePath(env, object, path, env.motionResolution() / 10.0);
            run.properties["revalidated BOOLEAN"] = revalidation.valid ? "1" : "0";
            run.properties["revalidation time REAL"] = std::to_string(revalidation.seconds);
            if (!revalidation.valid)
            {
                run.properties["solved BOOLEAN"] = "0";
                std::fprintf(stderr,
                             "\n[bench] %s / %s run %u (seed %u): the solved path FAILED re-validation at "
                             "10x resolution (%s); counted as not solved\n",
                             key.action.c_str(), key.planner.c_str(), key.run, key.seed, revalidation.problem.c_str());
            }
            std::ostringstream text;
            text << std::setprecision(17);
            path.printAsMatrix(text);
            return campaign::makeRunRecord(key, run.data, run.properties, run.wall, &revalidation, text.str());
        }
    } // namespace

    std::uint32_t runSeed(std::uint32_t baseSeed, const std::string &action, const std::string &planner, unsigned run)
    {
        // FNV-1a over the key, then a splitmix64 finaliser: the same on every machine and standard library.
        std::uint64_t h = 1469598103934665603ull;
        auto mix = [&h](const std::string &s)
        {
            for (unsigned char c : s)
                h = (h ^ c) * 1099511628211ull;
            h = (h ^ 0xffu) * 1099511628211ull; // separator, so ("ab","c") differs from ("a","bc")
        };
        mix(std::to_string(baseSeed));
        mix(action);
        mix(planner);
        mix(std::to_string(run));
        h += 0x9e3779b97f4a7c15ull;
        h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
        h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
        h ^= h >> 31;
        return static_cast<std::uint32_t>(h % 2147483646u) + 1u; // in [1, 2^31 - 1]: OMPL ignores seed 0
    }

    CampaignOutcome runCampaign(const Campaign &campaign, const BenchOptions &options)
    {
        const Experiment &exp = campaign.experiment;
        const unsigned runs = options.runs > 0 ? static_cast<unsigned>(options.runs) : campaign.runs;
        const double time = options.time > 0 ? options.time : campaign.time;
        campaign::checkSelection(campaign, options);
        const fs::path out(options.out);
        const campaign::DirectoryLock lock(out);
        campaign::claimForRuns(out, campaign::fingerprint(campaign, runs, time), options.resume);
        CampaignOutcome outcome;
        const std::vector<campaign::RunUnit> todo = campaign::unitsToRun(campaign, options, runs, out, outcome);

        std::optional<CampaignModel> model;
        if (!todo.empty())
            model.emplace(campaign, out);
        const auto t0 = std::chrono::steady_clock::now();
        for (const campaign::RunUnit &u : todo)
        {
            const ActionSpec &action = exp.actions[u.action];
            const auto [si, ppqc] = model->action(u.action);
            if (stopRequested())
            {
                outcome.interrupted = true;
                break;
            }
            const CampaignPlanner &p = campaign.planners[u.planner];
            const campaign::RunKey key{action.id, p.name, u.run, runSeed(campaign.seed, action.id, p.name, u.run),
                                       time};
            reseed(key.seed);
            const auto q0 = std::chrono::steady_clock::now();
            PathPlanningQueryPtr query = ppqc->construct(action, si, key.seed);
            BenchmarkedRun run =
                benchmarkOnce(key, p, campaign.memory, si, query, model->environment(), secondsSince(q0));
            if (stopRequested())
            {
                // The run was cut short: keeping it would record a failure that did not happen.
                outcome.interrupted = true;
                break;
            }
            campaign::writeRunRecord(out, key, judgedRecord(key, run, *query, *model->environment(), action.object));
            ++outcome.ran;
            const double elapsed = secondsSince(t0);
            if (options.progress)
                std::fprintf(stderr, "\r[bench] run %zu of %zu  %s / %s  elapsed %.0f s  remaining ~%.0f s   ",
                             outcome.skipped + outcome.ran, outcome.selected, action.id.c_str(), p.name.c_str(),
                             elapsed, elapsed / outcome.ran * (todo.size() - outcome.ran));
        }
        if (options.progress && outcome.ran)
            std::fprintf(stderr, "\n");
        outcome.summary = writeCampaignReport(options.out);
        return outcome;
    }
} // namespace ompl_semantic
