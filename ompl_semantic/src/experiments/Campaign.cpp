#include "ompl_semantic/experiments/Campaign.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "ompl_semantic/environment/YamlReader.h"
#include "ompl_semantic/planners/MultiLevelPlanner.h"
#include "ompl_semantic/planners/PlannerRegistry.h"
#include "ompl_semantic/planners/StockPlanner.h"
#include "ompl_semantic/query/QueryConstructor.h"

namespace ompl_semantic
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    namespace
    {
        const std::vector<std::string> kStrategies = {"G", "GT", "GTS", "GO", "GTO"};

        /** A planner as the campaign entry says, with its parameters set. \throws InputError. */
        ob::PlannerPtr makePlanner(const CampaignPlanner &p, const ob::SpaceInformationPtr &si,
                                   const std::shared_ptr<const Environment> &env)
        {
            ob::PlannerPtr planner;
            if (!p.strategy.empty())
            {
                auto ml = std::make_shared<MultiLevelPlanner>(si, env, p.name, strategyOptions(p.strategy));
                if (!p.planner.empty())
                    ml->setInnerPlanner(p.planner);
                planner = ml;
            }
            else
                planner = std::make_shared<StockPlanner>(si, p.name, allocatePlanner(p.planner, si), p.validStateSampler);
            for (const auto &[key, value] : p.params)
            {
                const FileLocation &at = p.paramLocations.at(key);
                if (!planner->params().hasParam(key))
                {
                    std::vector<std::string> names;
                    planner->params().getParamNames(names);
                    std::string known;
                    for (const auto &n : names)
                        known += (known.empty() ? "" : ", ") + n;
                    throw InputError(at, "planner '" + p.name + "': unknown parameter '" + key + "' (known: " + known + ")");
                }
                std::string range = planner->params()[key].getRangeSuggestion();
                bool ok = false;
                try
                {
                    ok = planner->params().setParam(key, value);
                }
                catch (const std::exception &)
                {
                    ok = false;
                }
                if (ok && !range.empty())
                {
                    // OMPL's range suggestion "lo:step:hi" is advice only; a campaign holds to it.
                    double lo = 0, step = 0, hi = 0;
                    char c1 = 0, c2 = 0;
                    std::istringstream in(range);
                    if (in >> lo >> c1 >> step >> c2 >> hi && c1 == ':' && c2 == ':')
                    {
                        const double v = std::strtod(value.c_str(), nullptr);
                        ok = v >= lo && v <= hi;
                    }
                }
                if (!ok)
                    throw InputError(at, "planner '" + p.name + "': parameter '" + key + "' rejects '" + value + "'" +
                                             (range.empty() ? std::string() : " (range " + range + ")"));
            }
            return planner;
        }

        double median(std::vector<double> v)
        {
            if (v.empty())
                return std::nan("");
            std::sort(v.begin(), v.end());
            const std::size_t n = v.size();
            return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
        }

        double quantile(std::vector<double> v, double q)
        {
            if (v.empty())
                return std::nan("");
            std::sort(v.begin(), v.end());
            const double pos = q * (v.size() - 1);
            const std::size_t i = static_cast<std::size_t>(std::floor(pos));
            const double f = pos - i;
            return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
        }

        std::string fixed(double v, int precision)
        {
            if (std::isnan(v))
                return "-";
            std::ostringstream s;
            s << std::fixed << std::setprecision(precision) << v;
            return s.str();
        }

        /** Benchmark prefixes planner names with "geometric_"; the campaign's names are without it. */
        std::string plannerName(const std::string &logged)
        {
            const std::string prefix = "geometric_";
            return logged.rfind(prefix, 0) == 0 ? logged.substr(prefix.size()) : logged;
        }

        /** Plots of samples and time per planner, one panel per action, log scale (Figs. 11, 17, 18). */
        const char *kPlotScript = R"PY(
import sqlite3, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
db, out = sys.argv[1], sys.argv[2]
con = sqlite3.connect(db)
exps = con.execute("select id, name, timelimit from experiments order by id").fetchall()
for column, label in (("time", "time (s)"), ("samples", "samples drawn")):
    fig, axes = plt.subplots(1, len(exps), figsize=(4.5 * len(exps), 4.2), squeeze=False)
    for ax, (eid, name, limit) in zip(axes[0], exps):
        rows = con.execute("select p.name, r.%s, r.solved from runs r join plannerConfigs p on p.id = r.plannerid "
                           "where r.experimentid = ? order by p.id" % column, (eid,)).fetchall()
        names = []
        for n, _, _ in rows:
            if n not in names:
                names.append(n)
        data = []
        for n in names:
            vals = [(v if (column != "time" or s) else limit) for m, v, s in rows if m == n and v is not None]
            data.append([max(v, 1e-4) for v in vals] or [float("nan")])
        ax.boxplot(data, labels=[n.replace("geometric_", "") for n in names])
        ax.set_yscale("log")
        ax.set_title(name)
        ax.set_ylabel(label + (" (unsolved at the limit)" if column == "time" else ""))
        ax.tick_params(axis="x", rotation=60)
    fig.tight_layout()
    fig.savefig("%s/%s.png" % (out, column))
)PY";

        double number(const ompl::tools::Benchmark::RunProperties &run, const std::string &key)
        {
            auto it = run.find(key);
            return it == run.end() ? std::nan("") : std::strtod(it->second.c_str(), nullptr);
        }

        /** The object drawn at every k-th state of the path, merged with the scene's other bodies. */
        void writeTrajectory(const Environment &env, const std::string &object, const og::PathGeometric &path,
                             const std::string &file)
        {
            TriangleMesh all;
            for (const auto &b : env.scene().bodies)
                if (b.name != object)
                    all.append(b.mesh.transformed(b.pose));
            og::PathGeometric dense(path);
            dense.interpolate(60);
            const RigidBody *body = env.scene().body(object);
            for (std::size_t k = 0; k < dense.getStateCount(); k += 3)
                all.append(body->mesh.transformed(stateToPose(dense.getState(k))));
            saveMeshFile(all, file, "obj");
        }
    }  // namespace

    Campaign loadCampaign(const std::string &path)
    {
        Campaign c;
        c.experiment = loadExperiment(path);
        const YAML::Node root = loadYamlFile(path);
        MapReader top(path, root, "campaign file");
        MapReader r(path, top.required("campaign"), "campaign");
        c.runs = static_cast<unsigned>(r.integer("runs", 10, 1, 100000));
        c.time = r.positive("time", 60.0);
        c.memory = r.positive("memory", 4096.0);
        c.seed = static_cast<std::uint32_t>(r.integer("seed", 1, 0, 2147483647));
        const YAML::Node ps = r.required("planners");
        if (!ps.IsSequence() || ps.size() == 0)
            r.fail(ps, "'planners' must be a non-empty list");
        for (std::size_t i = 0; i < ps.size(); ++i)
        {
            MapReader pr(path, ps[i], "planner " + std::to_string(i + 1));
            CampaignPlanner p;
            p.where = pr.location();
            if (pr.has("strategy"))
                p.strategy = pr.oneOf("strategy", kStrategies, "");
            if (pr.has("planner"))
            {
                YAML::Node n = pr.required("planner");
                p.planner = toName(path, n, "'planner'");
                if (!plannerRegistry().count(p.planner))
                {
                    try
                    {
                        allocatePlanner(p.planner, nullptr);
                    }
                    catch (const std::invalid_argument &e)
                    {
                        throw InputError(locationOf(path, n), e.what());
                    }
                }
            }
            if (p.strategy.empty() && p.planner.empty())
                pr.fail(pr.node(), "a planner entry needs 'strategy' (G, GT, GTS, GO, GTO) or 'planner' (a stock OMPL planner)");
            p.name = pr.name("name", p.strategy.empty() ? p.planner : p.strategy);
            for (const auto &other : c.planners)
                if (other.name == p.name)
                    pr.fail(pr.node(), "two planners are named '" + p.name + "'; give each variant its own 'name'");
            if (pr.has("valid_state_sampler"))
                p.validStateSampler =
                    pr.oneOf("valid_state_sampler", {"uniform", "gaussian", "obstacle_based", "bridge_test"}, "");
            if (pr.has("params"))
            {
                MapReader pp(path, pr.required("params"), "planner '" + p.name + "': params");
                for (const auto &kv : pr.required("params"))
                {
                    const std::string key = kv.first.Scalar();
                    if (!kv.second.IsScalar())
                        pp.fail(kv.second, "parameter '" + key + "' must be a scalar");
                    p.params[key] = kv.second.Scalar();
                    p.paramLocations[key] = locationOf(path, kv.first);
                    pp.optional(key);
                }
                pp.finish();
            }
            pr.finish();
            c.planners.push_back(p);
        }
        r.finish();

        // Check every planner and parameter now, on the real classes, so that a typo fails before hours of runs.
        auto env = std::shared_ptr<const Environment>(Environment::load(c.experiment.scenePath));
        auto si = makeSpaceInformation(*env, c.experiment.actions.front().object);
        for (const auto &p : c.planners)
            makePlanner(p, si, env);
        return c;
    }

    std::string runCampaign(const Campaign &campaign, const BenchOptions &options)
    {
        namespace fs = std::filesystem;
        fs::create_directories(options.out);
        const Experiment &exp = campaign.experiment;
        const unsigned runs = options.runs > 0 ? static_cast<unsigned>(options.runs) : campaign.runs;
        const double time = options.time > 0 ? options.time : campaign.time;
        std::vector<CampaignPlanner> planners;
        for (const auto &p : campaign.planners)
            if (options.only.empty() || std::find(options.only.begin(), options.only.end(), p.name) != options.only.end())
                planners.push_back(p);
        if (planners.empty())
            throw InputError({exp.file}, "--only selects none of the campaign's planners");

        std::shared_ptr<const Environment> env = Environment::load(exp.scenePath);
        const datalog::KnowledgeBase kb = buildKnowledge(*env, exp.actions, exp.knowledge);
        std::ostringstream summary;
        summary << "# Campaign " << fs::path(exp.file).filename().string() << "\n\n"
                << "Scene `" << exp.scenePath << "`, " << runs << " runs per planner, time limit " << time
                << " s, base seed " << campaign.seed << ". Times of unsolved runs are counted at the limit.\n";
        std::vector<std::string> logs;
        const auto t0 = std::chrono::steady_clock::now();
        const std::size_t total = exp.actions.size() * planners.size() * runs;
        std::size_t done = 0;

        for (const auto &action : exp.actions)
        {
            auto si = makeSpaceInformation(*env, action.object);
            QueryConstructor ppqc(*env, kb);
            PathPlanningQueryPtr query = ppqc.construct(action, si, campaign.seed);
            // An explicit objective whose first solution satisfies it: BIT* would otherwise install one with
            // threshold 0 on the shared problem and make every later planner run to the limit.
            auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
            objective->setCostThreshold(objective->infiniteCost());
            query->setOptimizationObjective(objective);

            // The oracle: validating the known-good path (straight approach to the aligned pose above the
            // opening, then the straight insertion) at the planning resolution.
            const InsertionRegion &r = query->region;
            const auto targets = r.orientation.targetRotations();
            ob::ScopedState<> above(si), inside(si);
            poseToState(r.pose(-std::max(2.0 * query->clearance, 1e-3), targets.front()), above.get());
            poseToState(r.pose(r.maxDepth, targets.front()), inside.get());
            const auto to = std::chrono::steady_clock::now();
            const bool approachValid = si->checkMotion(query->getStartState(0), above.get());
            const bool insertionValid = si->isValid(above.get()) && si->checkMotion(above.get(), inside.get());
            const double oracle = std::chrono::duration<double>(std::chrono::steady_clock::now() - to).count();

            QuerySetup setup(si, query);
            ompl::tools::Benchmark bench(setup, action.id);
            for (const auto &p : planners)
                bench.addPlanner(makePlanner(p, si, env));
            std::map<std::string, std::shared_ptr<og::PathGeometric>> firstPath;
            bench.setPostRunEvent([&](const ob::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &) {
                ++done;
                const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                if (options.progress)
                    std::fprintf(stderr, "\r[bench] run %zu of %zu  %s / %s  elapsed %.0f s  remaining ~%.0f s   ", done,
                                 total, action.id.c_str(), planner->getName().c_str(), elapsed,
                                 elapsed / done * (total - done));
                if (!firstPath.count(planner->getName()) && query->hasExactSolution())
                    firstPath[planner->getName()] =
                        std::make_shared<og::PathGeometric>(*query->getSolutionPath()->as<og::PathGeometric>());
            });
            ompl::tools::Benchmark::Request req(time, campaign.memory, runs);
            req.displayProgress = false;
            req.saveConsoleOutput = false;
            req.simplify = false;
            bench.benchmark(req);
            const std::string log = (fs::path(options.out) / (action.id + ".log")).string();
            bench.saveResultsToFile(log.c_str());
            logs.push_back(log);

            // Summary table.
            const auto &data = bench.getRecordedExperimentData();
            double gMedian = std::nan("");
            for (const auto &p : data.planners)
                if (plannerName(p.name) == "G")
                {
                    std::vector<double> t;
                    for (const auto &run : p.runs)
                        t.push_back(number(run, "solved BOOLEAN") > 0 ? number(run, "time REAL") : time);
                    gMedian = median(t);
                }
            summary << "\n## " << action.id << ": " << action.identity << " " << action.object << " into "
                    << action.reference << " (goal place " << query->goalPlace << ")\n\n"
                    << "Oracle (straight approach " << (approachValid ? "valid" : "in collision")
                    << ", straight insertion " << (insertionValid ? "valid" : "in collision")
                    << ") validated in " << fixed(oracle * 1e3, 2) << " ms.\n\n"
                    << "| planner | solved | median time (s) | quartiles (s) | x oracle | speed-up over G | median samples | median collision checks | median path length |\n"
                    << "|---|---|---|---|---|---|---|---|---|\n";
            for (const auto &p : data.planners)
            {
                std::vector<double> t, samples, checks, length;
                int solved = 0;
                for (const auto &run : p.runs)
                {
                    const bool ok = number(run, "solved BOOLEAN") > 0 && number(run, "approximate solution BOOLEAN") <= 0;
                    solved += ok ? 1 : 0;
                    t.push_back(ok ? number(run, "time REAL") : time);
                    if (!std::isnan(number(run, "samples INTEGER")))
                        samples.push_back(number(run, "samples INTEGER"));
                    if (!std::isnan(number(run, "collision checks INTEGER")))
                        checks.push_back(number(run, "collision checks INTEGER"));
                    if (ok)
                        length.push_back(number(run, "solution length REAL"));
                }
                const double m = median(t);
                summary << "| " << plannerName(p.name) << " | " << solved << "/" << p.runs.size() << " | " << fixed(m, 3) << " | "
                        << fixed(quantile(t, 0.25), 3) << " - " << fixed(quantile(t, 0.75), 3) << " | "
                        << fixed(m / std::max(oracle, 1e-9), 1) << " | " << fixed(gMedian / m, 1) << " | "
                        << fixed(median(samples), 0) << " | " << fixed(median(checks), 0) << " | "
                        << fixed(median(length), 3) << " |\n";
            }
            for (const auto &[name, path] : firstPath)
            {
                const std::string base = (fs::path(options.out) / (action.id + "_" + plannerName(name))).string();
                std::ofstream out(base + ".path");
                path->printAsMatrix(out);
                writeTrajectory(*env, action.object, *path, base + "_trajectory.obj");
            }
        }
        if (options.progress)
            std::fprintf(stderr, "\n");

        // The database, by OMPL's own script, so that Planner Arena opens it unchanged.
        const std::string db = (fs::path(options.out) / "results.db").string();
        fs::remove(db);
        std::string cmd = "ompl_benchmark_statistics";
        for (const auto &l : logs)
            cmd += " '" + l + "'";
        cmd += " -d '" + db + "' > '" + (fs::path(options.out) / "statistics.txt").string() + "' 2>&1";
        if (std::system(cmd.c_str()) != 0)
            summary << "\n(ompl_benchmark_statistics failed: see statistics.txt)\n";
        else
        {
            const std::string script = (fs::path(options.out) / "plot.py").string();
            std::ofstream(script) << kPlotScript;
            // Debian's interpreter, which python3-matplotlib belongs to, even when another python3 comes first.
            const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
            const std::string plot = python + " '" + script + "' '" + db + "' '" + options.out + "' >> '" +
                                     (fs::path(options.out) / "statistics.txt").string() + "' 2>&1";
            if (std::system(plot.c_str()) != 0)
                summary << "\n(plotting failed: see statistics.txt)\n";
            else
                summary << "\nPlots: time.png, samples.png. Database: results.db (Planner Arena opens it).\n";
        }
        const std::string text = summary.str();
        const std::string tmp = (fs::path(options.out) / "summary.md.tmp").string();
        std::ofstream(tmp) << text;
        fs::rename(tmp, fs::path(options.out) / "summary.md");
        return text;
    }
}  // namespace ompl_semantic
