#include "ompl_semantic/experiments/Campaign.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <optional>

#include <nlohmann/json.hpp>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include "ompl_semantic/environment/YamlReader.h"
#include "ompl_semantic/planners/MultiLevelPlanner.h"
#include "ompl_semantic/planners/OmplQuirks.h"
#include "ompl_semantic/planners/PlannerRegistry.h"
#include "ompl_semantic/planners/StockPlanner.h"
#include "ompl_semantic/planners/StopRequest.h"
#include "ompl_semantic/query/QueryConstructor.h"
#include "ompl_semantic/validators/SweptMotionValidator.h"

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
                planner =
                    std::make_shared<StockPlanner>(si, p.name, allocatePlanner(p.planner, si), p.validStateSampler);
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
                    throw InputError(at, "planner '" + p.name + "': unknown parameter '" + key + "' (known: " + known +
                                             ")");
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

        /** Plots of samples and time per planner, one panel per action, log scale (Figs. 11, 17, 18), and, when the
            actions differ in clearance, median time and success rate against clearance. Each PNG is written under
            a temporary name, then renamed. */
        const char *kPlotScript = R"PY(
import json, os, sqlite3, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
db, out = sys.argv[1], sys.argv[2]
con = sqlite3.connect(db)
exps = con.execute("select id, name, timelimit from experiments order by id").fetchall()

def save(fig, name):
    fig.tight_layout()
    tmp = os.path.join(out, name + ".tmp.png")
    fig.savefig(tmp)
    os.replace(tmp, os.path.join(out, name + ".png"))
    plt.close(fig)

def runs_of(eid, column, limit):
    rows = con.execute("select p.name, r.%s, r.solved from runs r join plannerConfigs p on p.id = r.plannerid "
                       "where r.experimentid = ? order by p.id, r.id" % column, (eid,)).fetchall()
    names, data = [], {}
    for n, v, s in rows:
        n = n.replace("geometric_", "")
        if n not in data:
            names.append(n)
            data[n] = []
        if column == "time" and not s:
            v = limit
        if v is not None:
            data[n].append(max(float(v), 1e-4))
    return names, data

for column, label in (("time", "time (s)"), ("samples", "samples drawn")):
    fig, axes = plt.subplots(1, len(exps), figsize=(4.5 * len(exps), 4.2), squeeze=False)
    for ax, (eid, name, limit) in zip(axes[0], exps):
        names, data = runs_of(eid, column, limit)
        ax.boxplot([data[n] or [float("nan")] for n in names], labels=names)
        ax.set_yscale("log")
        ax.set_title(name)
        ax.set_ylabel(label + (" (unsolved at the limit)" if column == "time" else ""))
        ax.tick_params(axis="x", rotation=60)
    save(fig, column)

clearance = json.load(open(os.path.join(out, "clearance.json")))
points = [(clearance[name], eid, limit) for eid, name, limit in exps if name in clearance]
if len(set(c for c, _, _ in points)) >= 2:
    points.sort()
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.2))
    series = {}
    for c, eid, limit in points:
        names, data = runs_of(eid, "time", limit)
        solved = dict(con.execute("select p.name, avg(r.solved) from runs r join plannerConfigs p on p.id = r.plannerid "
                                  "where r.experimentid = ? group by p.name", (eid,)).fetchall())
        for n in names:
            t = sorted(data[n])
            med = t[len(t) // 2] if len(t) % 2 else 0.5 * (t[len(t) // 2 - 1] + t[len(t) // 2])
            series.setdefault(n, []).append((c, med, 100.0 * solved.get("geometric_" + n, solved.get(n, 0.0))))
    for n, pts in series.items():
        left.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label=n)
        right.plot([p[0] for p in pts], [p[2] for p in pts], marker="o", label=n)
    left.set_yscale("log")
    left.set_xlabel("radial clearance (% of the object's width)")
    left.set_ylabel("median time (s), unsolved at the limit")
    right.set_xlabel("radial clearance (% of the object's width)")
    right.set_ylabel("solved runs (%)")
    right.set_ylim(-5, 105)
    for ax in (left, right):
        ax.invert_xaxis()
        ax.grid(True, alpha=0.3)
    right.legend(fontsize=8)
    save(fig, "clearance")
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
    } // namespace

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
                pr.fail(pr.node(),
                        "a planner entry needs 'strategy' (G, GT, GTS, GO, GTO) or 'planner' (a stock OMPL planner)");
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

    namespace
    {
        namespace fs = std::filesystem;
        using json = nlohmann::json;

        std::string readText(const fs::path &file)
        {
            std::ifstream in(file, std::ios::binary);
            if (!in)
                throw InputError({file.string()}, "cannot read the file");
            std::ostringstream s;
            s << in.rdbuf();
            return s.str();
        }

        json readJson(const fs::path &file)
        {
            try
            {
                return json::parse(readText(file));
            }
            catch (const json::exception &e)
            {
                throw InputError({file.string()}, std::string("not a valid campaign record: ") + e.what());
            }
        }

        /** Writes \a text to a temporary file beside \a file, flushes it to disk, then renames it over \a file, so
            that a crash leaves either the old file or the new one, never half of one. */
        void writeAtomically(const fs::path &file, const std::string &text)
        {
            const fs::path tmp = file.string() + ".tmp" + std::to_string(::getpid());
            const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (fd < 0)
                throw std::runtime_error("cannot write " + tmp.string() + ": " + std::strerror(errno));
            std::size_t done = 0;
            while (done < text.size())
            {
                const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
                if (n < 0 && errno == EINTR)
                    continue;
                if (n <= 0)
                {
                    const int err = errno;
                    ::close(fd);
                    throw std::runtime_error("cannot write " + tmp.string() + ": " + std::strerror(err));
                }
                done += static_cast<std::size_t>(n);
            }
            ::fsync(fd);
            ::close(fd);
            fs::rename(tmp, file);
        }

        /** The parts of a campaign that decide its runs; two directories may be resumed or merged only if equal. */
        json fingerprint(const Campaign &c, unsigned runs, double time)
        {
            json j;
            j["format"] = "ompl_semantic campaign 1";
            j["campaign_file"] = fs::absolute(c.experiment.file).lexically_normal().string();
            j["scene"] = fs::absolute(c.experiment.scenePath).lexically_normal().string();
            j["knowledge"] = json::array();
            for (const auto &k : c.experiment.knowledge)
                j["knowledge"].push_back(fs::absolute(k).lexically_normal().string());
            j["runs"] = runs;
            j["time"] = time;
            j["memory"] = c.memory;
            j["seed"] = c.seed;
            j["actions"] = json::array();
            for (const auto &a : c.experiment.actions)
                j["actions"].push_back(
                    {{"id", a.id}, {"identity", a.identity}, {"object", a.object}, {"reference", a.reference}});
            j["planners"] = json::array();
            for (const auto &p : c.planners)
                j["planners"].push_back({{"name", p.name},
                                         {"strategy", p.strategy},
                                         {"planner", p.planner},
                                         {"valid_state_sampler", p.validStateSampler},
                                         {"params", p.params}});
            return j;
        }

        /** The keys in which two fingerprints differ (paths may differ between machines of one campaign). */
        std::string differences(const json &a, const json &b)
        {
            std::string diff;
            for (const char *key : {"format", "runs", "time", "memory", "seed", "actions", "planners"})
                if (!a.contains(key) || !b.contains(key) || a[key] != b[key])
                {
                    std::string what = key;
                    if ((key == std::string("runs") || key == std::string("time")) && a.contains(key) &&
                        b.contains(key))
                        what += " (" + a[key].dump() + " there, " + b[key].dump() + " here)";
                    diff += (diff.empty() ? "" : ", ") + what;
                }
            return diff;
        }

        fs::path recordPath(const fs::path &dir, const std::string &action, const std::string &planner, unsigned run)
        {
            return dir / "runs" / action / planner / (std::to_string(run) + ".json");
        }

        std::size_t countRecords(const fs::path &dir)
        {
            std::size_t n = 0;
            if (fs::is_directory(dir / "runs"))
                for (const auto &e : fs::recursive_directory_iterator(dir / "runs"))
                    n += e.is_regular_file() && e.path().extension() == ".json" ? 1 : 0;
            return n;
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

        /** Benchmark with its experiment data writable, so that a .log can be written from runs recorded by
            several processes, in OMPL's own format. */
        class CampaignLog : public ompl::tools::Benchmark
        {
        public:
            CampaignLog(og::SimpleSetup &setup, const std::string &name) : ompl::tools::Benchmark(setup, name) {}
            CompleteExperiment &experiment() { return exp_; }
        };

        std::shared_ptr<og::PathGeometric> parsePath(const ob::SpaceInformationPtr &si, const std::string &text)
        {
            auto path = std::make_shared<og::PathGeometric>(si);
            std::istringstream in(text);
            std::string line;
            const unsigned dim = si->getStateSpace()->getDimension() + 1; // SE(3): x y z and a quaternion
            while (std::getline(in, line))
            {
                std::istringstream l(line);
                std::vector<double> v;
                double x;
                while (l >> x)
                    v.push_back(x);
                if (v.empty())
                    continue;
                if (v.size() != dim)
                    return nullptr;
                ob::ScopedState<> s(si);
                si->getStateSpace()->copyFromReals(s.get(), v);
                si->getStateSpace()->enforceBounds(s.get()); // normalises the quaternion the text rounded
                path->append(s.get());
            }
            return path->getStateCount() ? path : nullptr;
        }

        /** Quoted for a POSIX shell. */
        std::string quoted(const std::string &s)
        {
            std::string q = "'";
            for (char c : s)
                q += c == '\'' ? std::string("'\\''") : std::string(1, c);
            return q + "'";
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
        for (const auto &name : options.only)
            if (std::none_of(campaign.planners.begin(), campaign.planners.end(),
                             [&](const CampaignPlanner &p) { return p.name == name; }))
            {
                std::string known;
                for (const auto &p : campaign.planners)
                    known += (known.empty() ? "" : ", ") + p.name;
                throw InputError({exp.file},
                                 "--only names '" + name + "', which is not a planner of the campaign (" + known + ")");
            }
        if (options.shardCount == 0 || options.shardIndex == 0 || options.shardIndex > options.shardCount)
            throw InputError({exp.file}, "--shard I/N needs 1 <= I <= N");

        const fs::path out(options.out);
        fs::create_directories(out / "runs");
        const fs::path meta = out / "campaign.json";
        const json fp = fingerprint(campaign, runs, time);
        const std::size_t existing = countRecords(out);
        if (fs::exists(meta))
        {
            const std::string diff = differences(readJson(meta), fp);
            if (!diff.empty())
                throw InputError({meta.string()}, "holds runs of another campaign (it differs in " + diff +
                                                      "); choose another --out, or run it with the same options");
        }
        if (existing > 0 && !options.resume)
            throw InputError({out.string()},
                             "already holds " + std::to_string(existing) +
                                 " finished runs; pass --resume to complete that campaign, or choose another --out");
        writeAtomically(meta, fp.dump(2) + "\n");

        // The units of work: (action, planner, run), numbered in campaign order; a shard takes every N-th.
        struct Unit
        {
            std::size_t action, planner;
            unsigned run;
        };
        std::vector<Unit> todo;
        CampaignOutcome outcome;
        for (std::size_t a = 0; a < exp.actions.size(); ++a)
            for (std::size_t p = 0; p < campaign.planners.size(); ++p)
                for (unsigned r = 0; r < runs; ++r)
                {
                    const std::size_t index = (a * campaign.planners.size() + p) * runs + r;
                    if (index % options.shardCount != options.shardIndex - 1)
                        continue;
                    if (!options.only.empty() && std::find(options.only.begin(), options.only.end(),
                                                           campaign.planners[p].name) == options.only.end())
                        continue;
                    ++outcome.selected;
                    if (fs::exists(recordPath(out, exp.actions[a].id, campaign.planners[p].name, r)))
                        ++outcome.skipped;
                    else
                        todo.push_back({a, p, r});
                }

        std::shared_ptr<const Environment> env;
        std::optional<datalog::KnowledgeBase> kb;
        if (!todo.empty())
        {
            // The phases a user waits for before any planner runs, once per campaign process (phases.json; the
            // first process of a campaign writes it, shards and resumed runs keep it).
            const auto m0 = std::chrono::steady_clock::now();
            env = Environment::load(exp.scenePath);
            const auto m1 = std::chrono::steady_clock::now();
            kb.emplace(buildKnowledge(*env, exp.actions, exp.knowledge));
            const auto m2 = std::chrono::steady_clock::now();
            if (!fs::exists(out / "phases.json"))
                writeAtomically(out / "phases.json",
                                json{{"model", std::chrono::duration<double>(m1 - m0).count()},
                                     {"knowledge", std::chrono::duration<double>(m2 - m1).count()}}
                                        .dump(2) +
                                    "\n");
        }
        // Runs in run-major order (run 0 of every action and planner, then run 1, ...), so that a campaign cut
        // short has every pair at the same number of runs, give or take one.
        std::stable_sort(todo.begin(), todo.end(), [](const Unit &x, const Unit &y) { return x.run < y.run; });
        struct ActionContext
        {
            ob::SpaceInformationPtr si;
            std::unique_ptr<QueryConstructor> ppqc;
        };
        std::vector<ActionContext> contexts(exp.actions.size());
        auto context = [&](std::size_t a) -> ActionContext &
        {
            ActionContext &ctx = contexts[a];
            if (ctx.si)
                return ctx;
            const ActionSpec &action = exp.actions[a];
            ctx.si = makeSpaceInformation(*env, action.object);
            ctx.ppqc = std::make_unique<QueryConstructor>(*env, *kb);
            auto &si = ctx.si;
            auto &ppqc = *ctx.ppqc;
            // The oracle: validating the known-good path (straight approach to the aligned pose above the
            // opening, then the straight insertion) at the planning resolution; the median of five.
            {
                PathPlanningQueryPtr query = ppqc.construct(action, si, campaign.seed);
                const InsertionRegion &r = query->region;
                const auto targets = r.orientation.targetRotations();
                ob::ScopedState<> above(si), inside(si);
                poseToState(r.pose(-std::max(2.0 * query->clearance, 1e-3), targets.front()), above.get());
                poseToState(r.pose(r.maxDepth, targets.front()), inside.get());
                std::vector<double> times;
                bool approachValid = false, insertionValid = false;
                for (int k = 0; k < 5; ++k)
                {
                    const auto to = std::chrono::steady_clock::now();
                    approachValid = si->checkMotion(query->getStartState(0), above.get());
                    insertionValid = si->isValid(above.get()) && si->checkMotion(above.get(), inside.get());
                    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - to).count());
                }
                const Clearance *c = env->clearance(action.object, query->goalPlace);
                json o = {{"action", action.id},
                          {"seconds", median(times)},
                          {"approach_valid", approachValid},
                          {"insertion_valid", insertionValid},
                          {"goal_place", query->goalPlace},
                          {"clearance", query->clearance},
                          {"clearance_percent", c ? 100.0 * c->relative() : std::nan("")}};
                fs::create_directories(out / "oracle");
                writeAtomically(out / "oracle" / (action.id + ".json"), o.dump(2) + "\n");
            }
            return ctx;
        };
        const auto t0 = std::chrono::steady_clock::now();
        for (const Unit &u : todo)
        {
            const ActionSpec &action = exp.actions[u.action];
            ActionContext &ctx = context(u.action);
            const ob::SpaceInformationPtr &si = ctx.si;
            QueryConstructor &ppqc = *ctx.ppqc;
            if (stopRequested())
            {
                outcome.interrupted = true;
                break;
            }
            const CampaignPlanner &p = campaign.planners[u.planner];
            const std::uint32_t seed = runSeed(campaign.seed, action.id, p.name, u.run);
            reseed(seed);
            const auto q0 = std::chrono::steady_clock::now();
            PathPlanningQueryPtr query = ppqc.construct(action, si, seed);
            const double queryTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - q0).count();
            // An explicit objective whose first solution satisfies it: BIT* would otherwise install one with
            // threshold 0 on the shared problem and make every later planner run to the limit. Its informed
            // sampler is bounded (see BoundedInformedPathLength: OMPL 1.5.2's BIT* loops forever without it).
            query->setOptimizationObjective(std::make_shared<BoundedInformedPathLength>(si));
            QuerySetup setup(si, query);
            ompl::tools::Benchmark bench(setup, action.id);
            ob::PlannerPtr planner = makePlanner(p, si, env);
            if (auto ml = std::dynamic_pointer_cast<MultiLevelPlanner>(planner))
                ml->setTimeLimit(time);
            else if (auto stock = std::dynamic_pointer_cast<StockPlanner>(planner))
                stock->setTimeLimit(time);
            bench.addPlanner(planner);
            ompl::tools::Benchmark::Request req(time, campaign.memory, 1);
            req.displayProgress = false;
            req.saveConsoleOutput = false;
            req.simplify = false;
            // OMPL's Benchmark stops the planner once the process's resident set has grown by `memory` MB since
            // benchmark() began, and records the resident set at the end as "memory REAL"; the growth is judged
            // from the resident set at the start, recorded here.
            const double memoryAtStart = static_cast<double>(ompl::machine::getProcessMemoryUsage()) / (1024.0 * 1024.0);
            const auto w0 = std::chrono::steady_clock::now();
            bench.benchmark(req);
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
            if (stopRequested())
            {
                // The run was cut short: keeping it would record a failure that did not happen.
                outcome.interrupted = true;
                break;
            }
            const auto &data = bench.getRecordedExperimentData();
            auto properties = data.planners.at(0).runs.at(0);
            properties["seed INTEGER"] = std::to_string(seed);
            properties["run INTEGER"] = std::to_string(u.run);
            properties["memory at start REAL"] = std::to_string(memoryAtStart);
            properties["query time REAL"] = std::to_string(queryTime);
            // A solved path is judged again, independently of the validator that found it (as `plan` does): the
            // discrete, conservative validator at ten times the resolution. A path that fails is not solved.
            PathRevalidation revalidation;
            const bool exact = query->hasExactSolution();
            if (exact)
            {
                revalidation = revalidatePath(*env, action.object, *query->getSolutionPath()->as<og::PathGeometric>(),
                                              env->motionResolution() / 10.0);
                properties["revalidated BOOLEAN"] = revalidation.valid ? "1" : "0";
                properties["revalidation time REAL"] = std::to_string(revalidation.seconds);
                if (!revalidation.valid)
                {
                    properties["solved BOOLEAN"] = "0";
                    std::fprintf(stderr, "\n[bench] %s / %s run %u (seed %u): the solved path FAILED re-validation at "
                                         "10x resolution (%s); counted as not solved\n",
                                 action.id.c_str(), p.name.c_str(), u.run, seed, revalidation.problem.c_str());
                }
            }
            json rec = {{"action", action.id},
                        {"planner", p.name},
                        {"logged_name", data.planners.at(0).name},
                        {"run", u.run},
                        {"seed", seed},
                        {"time_limit", time},
                        {"wall", wall},
                        {"properties", properties},
                        {"common", data.planners.at(0).common},
                        {"host", data.host},
                        {"cpu", data.cpuInfo},
                        {"setup", data.setupInfo}};
            if (exact)
            {
                rec["revalidated"] = revalidation.valid;
                if (!revalidation.valid)
                    rec["revalidation_problem"] = revalidation.problem;
            }
            if (exact)
            {
                std::ostringstream path;
                path << std::setprecision(17);
                query->getSolutionPath()->as<og::PathGeometric>()->printAsMatrix(path);
                rec["path"] = path.str();
            }
            const fs::path file = recordPath(out, action.id, p.name, u.run);
            fs::create_directories(file.parent_path());
            writeAtomically(file, rec.dump() + "\n");
            ++outcome.ran;
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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

    std::string mergeCampaigns(const std::vector<std::string> &dirs, const std::string &outDir)
    {
        const fs::path out(outDir);
        json fp;
        for (const auto &d : dirs)
        {
            const fs::path meta = fs::path(d) / "campaign.json";
            if (!fs::exists(meta))
                throw InputError({d},
                                 "not a campaign directory (no campaign.json): give the --out directories of `bench`");
            const json j = readJson(meta);
            if (fp.is_null())
                fp = j;
            else if (const std::string diff = differences(fp, j); !diff.empty())
                throw InputError({meta.string()}, "belongs to another campaign than " +
                                                      (fs::path(dirs.front()) / "campaign.json").string() +
                                                      " (they differ in " + diff + ")");
        }
        if (fs::exists(out / "campaign.json"))
            if (const std::string diff = differences(readJson(out / "campaign.json"), fp); !diff.empty())
                throw InputError({(out / "campaign.json").string()},
                                 "belongs to another campaign (it differs in " + diff + ")");
        fs::create_directories(out / "runs");
        fs::create_directories(out / "oracle");
        writeAtomically(out / "campaign.json", fp.dump(2) + "\n");
        for (const auto &d : dirs)
        {
            const fs::path dir(d);
            if (fs::equivalent(dir, out))
                continue;
            if (fs::is_directory(dir / "oracle"))
                for (const auto &e : fs::directory_iterator(dir / "oracle"))
                    if (e.path().extension() == ".json" && !fs::exists(out / "oracle" / e.path().filename()))
                        writeAtomically(out / "oracle" / e.path().filename(), readText(e.path()));
            if (!fs::is_directory(dir / "runs"))
                continue;
            for (const auto &e : fs::recursive_directory_iterator(dir / "runs"))
            {
                if (!e.is_regular_file() || e.path().extension() != ".json")
                    continue;
                const fs::path target = out / fs::relative(e.path(), dir);
                const std::string text = readText(e.path());
                if (fs::exists(target))
                {
                    const json a = readJson(target), b = json::parse(text);
                    if (a.value("seed", 0u) != b.value("seed", 0u))
                        throw InputError({e.path().string()},
                                         "disagrees with " + target.string() + " on the seed of the run");
                    continue; // the same run, done twice (a shard rerun): keep the first
                }
                fs::create_directories(target.parent_path());
                writeAtomically(target, text);
            }
        }
        return writeCampaignReport(outDir);
    }

    std::string writeCampaignReport(const std::string &dirName)
    {
        const fs::path dir(dirName);
        const fs::path meta = dir / "campaign.json";
        if (!fs::exists(meta))
            throw InputError({dirName}, "not a campaign directory (no campaign.json)");
        const json fp = readJson(meta);
        const unsigned runs = fp.at("runs").get<unsigned>();
        const double time = fp.at("time").get<double>();
        const json &actions = fp.at("actions");
        const json &planners = fp.at("planners");

        // Model and knowledge, built once per campaign (phases.json, absent in directories of older binaries).
        double modelTime = std::nan(""), knowledgeTime = std::nan("");
        if (fs::exists(dir / "phases.json"))
        {
            const json ph = readJson(dir / "phases.json");
            modelTime = ph.value("model", std::nan(""));
            knowledgeTime = ph.value("knowledge", std::nan(""));
        }
        std::ostringstream body;
        std::size_t present = 0;
        std::vector<std::string> logs, missing;
        json clearance = json::object();
        std::shared_ptr<const Environment> env; // loaded for the trajectories only
        og::SimpleSetup logSetup(std::make_shared<ob::SE3StateSpace>());

        for (const auto &action : actions)
        {
            const std::string id = action.at("id");
            json oracle;
            if (fs::exists(dir / "oracle" / (id + ".json")))
                oracle = readJson(dir / "oracle" / (id + ".json"));

            // The recorded runs of each planner, in campaign order.
            struct PlannerRuns
            {
                std::string name, logged;
                bool stock = false;
                std::vector<json> runs;
            };
            std::vector<PlannerRuns> rows;
            for (const auto &p : planners)
            {
                PlannerRuns pr{p.at("name"), "", p.at("strategy").get<std::string>().empty(), {}};
                for (unsigned r = 0; r < runs; ++r)
                {
                    const fs::path file = recordPath(dir, id, pr.name, r);
                    if (fs::exists(file))
                        pr.runs.push_back(readJson(file));
                }
                present += pr.runs.size();
                if (pr.runs.size() < runs)
                    missing.push_back(id + "/" + pr.name + " (" + std::to_string(runs - pr.runs.size()) + " of " +
                                      std::to_string(runs) + ")");
                if (!pr.runs.empty())
                {
                    pr.logged = pr.runs.front().at("logged_name");
                    rows.push_back(std::move(pr));
                }
            }
            body << "\n## " << id << ": " << action.at("identity").get<std::string>() << " "
                 << action.at("object").get<std::string>() << " into " << action.at("reference").get<std::string>();
            if (rows.empty())
            {
                body << "\n\nNo finished runs.\n";
                continue;
            }
            const double oracleTime = oracle.is_null() ? std::nan("") : oracle.at("seconds").get<double>();
            if (!oracle.is_null())
            {
                const double pct = oracle.at("clearance_percent").is_number()
                                       ? oracle.at("clearance_percent").get<double>()
                                       : std::nan("");
                if (!std::isnan(pct))
                    clearance[id] = pct;
                body << " (goal place " << oracle.at("goal_place").get<std::string>() << ", radial clearance "
                     << fixed(oracle.at("clearance").get<double>() * 1e3, 3) << " mm = " << fixed(pct, 2) << " %)\n\n"
                     << "Oracle (straight approach "
                     << (oracle.at("approach_valid").get<bool>() ? "valid" : "in collision") << ", straight insertion "
                     << (oracle.at("insertion_valid").get<bool>() ? "valid" : "in collision") << ") validated in "
                     << fixed(oracleTime * 1e3, 2) << " ms (median of 5).\n\n";
            }
            else
                body << "\n\n(no oracle measurement in this directory)\n\n";

            // The .log, in OMPL's format, from the recorded runs.
            CampaignLog log(logSetup, id);
            auto &e = log.experiment();
            e.name = id;
            e.maxTime = time;
            const double campaignMemory = fp.at("memory").get<double>();
            e.maxMem = campaignMemory;
            e.runCount = runs;
            e.seed = fp.at("seed").get<std::uint32_t>();
            e.startTime = ompl::time::now();
            e.totalDuration = 0.0;
            const json &first = rows.front().runs.front();
            e.host = first.value("host", "");
            e.cpuInfo = first.value("cpu", "");
            e.setupInfo = first.value("setup", "");

            struct Stats
            {
                std::string name;
                bool stock = false;
                int solved = 0, n = 0, revalidated = 0, rejected = 0;
                int outOfTime = 0, outOfMemory = 0, stoppedEarly = 0;  ///< unsolved runs: reached the time limit / the memory limit / neither
                double median = 0, q1 = 0, q3 = 0, samples = 0, checks = 0, length = 0, overshoot = std::nan("");
                double innerSteps = std::nan("");  ///< median steps that ran the inner planner (strategies only)
                double corridorSteps = std::nan("");  ///< median steps made along a corridor of free cells (strategies only)
                double endToEnd = std::nan("");    ///< model + knowledge + median over runs of (query + solve)
                std::string path;
            };
            std::vector<Stats> stats;
            for (const auto &pr : rows)
            {
                ompl::tools::Benchmark::PlannerExperiment pe;
                pe.name = pr.logged;
                pe.common = pr.runs.front().at("common").get<ompl::tools::Benchmark::RunProperties>();
                Stats s;
                s.name = pr.name;
                s.stock = pr.stock;
                std::vector<double> t, samples, checks, length, inner, corridor, waited;
                for (const auto &rec : pr.runs)
                {
                    const auto run = rec.at("properties").get<ompl::tools::Benchmark::RunProperties>();
                    pe.runs.push_back(run);
                    e.totalDuration += rec.value("wall", 0.0);
                    const bool ok =
                        number(run, "solved BOOLEAN") > 0 && number(run, "approximate solution BOOLEAN") <= 0;
                    s.solved += ok ? 1 : 0;
                    ++s.n;
                    if (const double r = number(run, "revalidated BOOLEAN"); !std::isnan(r))
                        (r > 0 ? s.revalidated : s.rejected) += 1;
                    t.push_back(ok ? number(run, "time REAL") : time);
                    if (!std::isnan(number(run, "query time REAL")))
                        waited.push_back(number(run, "query time REAL") + t.back());
                    // Why an unsolved run failed: it used its time, or it gave up (or was refused) before the limit.
                    // The memory limit: OMPL's Benchmark stops the planner when the process has grown by `memory` MB
                    // since the run began ("memory REAL" is the resident set at the end).
                    const double grown = number(run, "memory REAL") - number(run, "memory at start REAL");
                    if (!ok)
                        (number(run, "time REAL") >= 0.99 * time ? s.outOfTime
                         : grown >= 0.95 * campaignMemory        ? s.outOfMemory
                                                                 : s.stoppedEarly) += 1;
                    if (!std::isnan(number(run, "inner planner steps INTEGER")))
                    {
                        inner.push_back(number(run, "inner planner steps INTEGER"));
                        const double c = number(run, "corridor steps INTEGER");
                        corridor.push_back(std::isnan(c) ? 0.0 : c);
                    }
                    // Overshoot: how far past the limit a run that reached it returned, solved or not.
                    if (const double over = number(run, "time REAL") - time; over >= 0.0)
                        s.overshoot = std::isnan(s.overshoot) ? over : std::max(s.overshoot, over);
                    if (!std::isnan(number(run, "samples INTEGER")))
                        samples.push_back(number(run, "samples INTEGER"));
                    if (!std::isnan(number(run, "collision checks INTEGER")))
                        checks.push_back(number(run, "collision checks INTEGER"));
                    if (ok)
                        length.push_back(number(run, "solution length REAL"));
                    if (ok && s.path.empty() && rec.contains("path"))
                        s.path = rec.at("path").get<std::string>();
                }
                s.median = median(t);
                if (!waited.empty())
                    s.endToEnd = modelTime + knowledgeTime + median(waited);
                s.q1 = quantile(t, 0.25);
                s.q3 = quantile(t, 0.75);
                s.samples = median(samples);
                s.checks = median(checks);
                s.length = median(length);
                if (!inner.empty())
                {
                    s.innerSteps = median(inner);
                    s.corridorSteps = median(corridor);
                }
                stats.push_back(s);
                e.planners.push_back(std::move(pe));
            }
            const fs::path logFile = dir / (id + ".log");
            std::ostringstream logText;
            log.saveResultsToStream(logText);
            writeAtomically(logFile, logText.str());
            logs.push_back(logFile.string());

            // A reference median is a lower bound when at least half its runs were unsolved (counted at the limit).
            auto censored = [](const Stats &s) { return 2 * (s.n - s.solved) >= s.n; };
            auto ratio = [&](const Stats *ref, const Stats &s) -> std::string
            {
                if (!ref)
                    return "-";
                return (censored(*ref) ? "≥" : "") + fixed(ref->median / s.median, 1);
            };
            const Stats *g = nullptr, *bestStock = nullptr;
            for (const auto &s : stats)
            {
                if (s.name == "G")
                    g = &s;
                if (s.stock && (!bestStock || s.median < bestStock->median))
                    bestStock = &s;
            }
            if (!std::isnan(modelTime))
                body << "The environment model took " << fixed(modelTime, 3) << " s and the knowledge (rules) "
                     << fixed(knowledgeTime, 3) << " s, once per campaign; every run then builds its query. The times "
                     << "of the table are solve time only; *end to end* adds the model, the knowledge and the run's "
                     << "query: what one `plan` waits before the re-validation. The stock planners get the same "
                     << "query (its goal region), so theirs include it too; a stock OMPL program would not build the "
                     << "model, so compare their solve time with the strategies' end to end for the fair speed-up.\n\n";
            if (bestStock)
                body << "Best stock planner: " << bestStock->name << " (median " << fixed(bestStock->median, 3)
                     << " s, " << bestStock->solved << "/" << bestStock->n << " solved"
                     << (censored(*bestStock) ? "; a lower bound" : "") << ").\n\n";
            body << "| planner | solved | median time (s) | quartiles (s) | x oracle | speed-up over G | speed-up over "
                    "best stock "
                    "| unsolved: out of time / out of memory / stopped early | median inner-planner / corridor steps "
                    "| median samples | median collision checks | median path length | max overshoot of the time limit (ms) "
                    "| median end to end (s) |\n"
                 << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
            for (const auto &s : stats)
                body << "| " << s.name << " | " << s.solved << "/" << s.n << " | " << fixed(s.median, 3) << " | "
                     << fixed(s.q1, 3) << " - " << fixed(s.q3, 3) << " | " << fixed(s.median / oracleTime, 1) << " | "
                     << ratio(g, s) << " | " << ratio(bestStock, s) << " | " << s.outOfTime << " / " << s.outOfMemory << " / " << s.stoppedEarly
                     << " | " << (std::isnan(s.innerSteps) ? std::string("-") : fixed(s.innerSteps, 1) + " / " + fixed(s.corridorSteps, 1)) << " | "
                     << fixed(s.samples, 0) << " | "
                     << fixed(s.checks, 0) << " | " << fixed(s.length, 3) << " | " << fixed(s.overshoot * 1e3, 1)
                     << " | " << fixed(s.endToEnd, 3) << " |\n";

            {
                int checked = 0, rejected = 0;
                for (const auto &s : stats)
                {
                    checked += s.revalidated + s.rejected;
                    rejected += s.rejected;
                }
                body << "\nRe-validation: " << checked << " solved paths re-checked by the discrete validator at 10x "
                     << "resolution (independent of the swept validator that planned them); " << rejected
                     << " failed and are counted as not solved";
                for (const auto &s : stats)
                    if (s.rejected > 0)
                        body << " (" << s.name << ": " << s.rejected << ")";
                body << ".\n";
            }

            // For the first solved run of each planner: its path and the scene with the object drawn along it.
            for (const auto &s : stats)
            {
                if (s.path.empty())
                    continue;
                const std::string base = id + "_" + s.name;
                writeAtomically(dir / (base + ".path"), s.path);
                try
                {
                    if (!env)
                        env = Environment::load(fp.at("scene").get<std::string>());
                    auto si = makeSpaceInformation(*env, action.at("object").get<std::string>());
                    if (auto path = parsePath(si, s.path))
                    {
                        // assimp writes X.obj and X.mtl side by side; both go through a private directory.
                        const fs::path tmp = dir / (".tmp" + std::to_string(::getpid()));
                        fs::create_directories(tmp);
                        writeTrajectory(*env, action.at("object").get<std::string>(), *path,
                                        (tmp / (base + "_trajectory.obj")).string());
                        if (fs::exists(tmp / (base + "_trajectory.mtl")))
                            fs::rename(tmp / (base + "_trajectory.mtl"), dir / (base + "_trajectory.mtl"));
                        fs::rename(tmp / (base + "_trajectory.obj"), dir / (base + "_trajectory.obj"));
                        fs::remove_all(tmp);
                    }
                }
                catch (const std::exception &ex)
                {
                    body << "\n(no trajectory for " << s.name << ": " << ex.what() << ")\n";
                }
            }
        }

        std::ostringstream summary;
        const std::size_t expected = actions.size() * planners.size() * runs;
        summary << "# Campaign " << fs::path(fp.at("campaign_file").get<std::string>()).filename().string() << "\n\n"
                << "Scene `" << fp.at("scene").get<std::string>() << "`, " << runs << " runs per planner, time limit "
                << time << " s, base seed " << fp.at("seed")
                << ". Times of unsolved runs are counted at the limit; a ratio marked ≥ "
                << "is a lower bound (its reference solved at most half its runs). Every run's seed is in "
                << "runs/ACTION/PLANNER/RUN.json and in the `seed` column of the database's runs table.\n";
        if (present < expected)
        {
            summary << "\n**Incomplete: " << present << " of " << expected << " runs.** Missing:";
            for (std::size_t i = 0; i < missing.size() && i < 12; ++i)
                summary << (i ? "," : "") << " " << missing[i];
            if (missing.size() > 12)
                summary << " and " << missing.size() - 12 << " more";
            summary << ". `bench --resume` with the same --out completes it; `merge` combines shards.\n";
        }
        summary << body.str();

        // The database, by OMPL's own script, so that Planner Arena opens it unchanged.
        if (!logs.empty())
        {
            writeAtomically(dir / "clearance.json", clearance.dump() + "\n");
            const fs::path db = dir / "results.db", dbTmp = dir / ("results.db.tmp" + std::to_string(::getpid()));
            const fs::path statistics = dir / "statistics.txt";
            fs::remove(dbTmp);
            std::string cmd = "ompl_benchmark_statistics";
            for (const auto &l : logs)
                cmd += " " + quoted(l);
            cmd += " -d " + quoted(dbTmp.string()) + " > " + quoted(statistics.string()) + " 2>&1";
            if (std::system(cmd.c_str()) != 0 || !fs::exists(dbTmp))
                summary << "\n(ompl_benchmark_statistics failed: see statistics.txt)\n";
            else
            {
                fs::rename(dbTmp, db);
                const fs::path script = dir / "plot.py";
                writeAtomically(script, kPlotScript);
                // Debian's interpreter, which python3-matplotlib belongs to, even when another python3 comes first.
                const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
                const std::string plot = python + " " + quoted(script.string()) + " " + quoted(db.string()) + " " +
                                         quoted(dir.string()) + " >> " + quoted(statistics.string()) + " 2>&1";
                if (std::system(plot.c_str()) != 0)
                    summary << "\n(plotting failed: see statistics.txt)\n";
                else
                    summary << "\nPlots: time.png, samples.png"
                            << (fs::exists(dir / "clearance.png") ? ", clearance.png" : "")
                            << ". Database: results.db (Planner Arena opens it).\n";
            }
        }
        const std::string text = summary.str();
        writeAtomically(dir / "summary.md", text);
        return text;
    }
} // namespace ompl_semantic
