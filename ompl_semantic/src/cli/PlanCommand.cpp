// ompl-semantic plan EXPERIMENT.yaml: plans one primitive action with one strategy.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "Commands.h"
#include "ompl_semantic/query/ActionWords.h"
#include "ompl_semantic/planners/MultiLevelPlanner.h"
#include "ompl_semantic/planners/PlannerRegistry.h"
#include "ompl_semantic/query/QueryConstructor.h"
#include "ompl_semantic/validators/SweptMotionValidator.h"

namespace ompl_semantic::cli
{
    namespace
    {
        struct PlanOptions
        {
            std::string experiment;
            int action = 1;
            std::string strategy, planner;
            long long seed = -1;
            double time = 0.0;
            std::string out = ".";
            bool json = false;
            bool verbose = false;
            std::vector<std::string> params;
        } opt;

        /** What the run uses: the command line's choices over the experiment's. */
        struct PlanSettings
        {
            std::uint32_t seed = 0;
            std::string strategy, inner;
            double timeLimit = 0.0;
        };

        /** The phases of the whole time a user waits (seconds, wall clock): what `--json` reports as "phases". */
        struct Phases
        {
            double model = 0.0, knowledge = 0.0, query = 0.0, setup = 0.0, solve = 0.0, revalidation = 0.0, total = 0.0;
        };

        /** The solve's outcome and its path, re-validated at ten times the planning resolution. */
        struct PlanOutcome
        {
            ompl::base::PlannerStatus status;
            bool solved = false;
            std::string pathFile;
            double length = 0.0;
            bool revalidated = false;
            std::string revalidationProblem;
            std::size_t states = 0;
            std::string usedPlace;
            std::optional<double> depth;  ///< insert: how far the leading point (a peg's tip) ended past the opening
        };

        /** How far past the opening of the goal place used the path's last state has the leading point. */
        std::optional<double> depthReached(const ActionSpec &action, const PathPlanningQuery &query, const std::string &used,
                                           const ompl::geometric::PathGeometric &path)
        {
            if (action.identity != "insert" || path.getStateCount() == 0)
                return std::nullopt;
            for (const auto &c : query.candidates)
                if (c.place == (used.empty() ? query.goalPlace : used))
                {
                    const Eigen::Isometry3d end = stateToPose(path.getState(path.getStateCount() - 1));
                    return (end * c.region.leadBody - c.region.openingCenter).dot(c.region.into);
                }
            return std::nullopt;
        }

        /** Seconds of wall clock since the start, or since the previous lap. */
        class Stopwatch
        {
        public:
            double lap()
            {
                const auto now = std::chrono::steady_clock::now();
                const double s = std::chrono::duration<double>(now - last_).count();
                last_ = now;
                return s;
            }
            double total() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

        private:
            std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_ = start_;
        };

        /** The seed (set at once: it must precede every RNG the process creates, or runs are not reproducible),
            the action index, the strategy, the inner planner (which must exist) and the time limit. */
        PlanSettings resolveSettings(const Experiment &exp)
        {
            PlanSettings run;
            run.seed = opt.seed >= 0 ? static_cast<std::uint32_t>(opt.seed) : exp.seed;
            ompl::RNG::setSeed(run.seed);
            if (opt.action < 1 || opt.action > static_cast<int>(exp.actions.size()))
                throw InputError({exp.file}, "--action " + std::to_string(opt.action) + ": the experiment has " +
                                                 std::to_string(exp.actions.size()) + " action(s)");
            run.strategy = opt.strategy.empty() ? exp.strategy : opt.strategy;
            run.inner = opt.planner.empty() ? exp.planner : opt.planner;
            run.timeLimit = opt.time > 0 ? opt.time : exp.time;
            if (!plannerRegistry().count(run.inner))
            {
                try
                {
                    allocatePlanner(run.inner, nullptr);
                }
                catch (const std::invalid_argument &e)
                {
                    throw InputError({exp.file}, e.what());
                }
            }
            return run;
        }

        /** Each `--param NAME=VALUE`, which must name a declared parameter of the strategy. */
        void setParams(MultiLevelPlanner &planner, const std::string &strategy)
        {
            for (const auto &p : opt.params)
            {
                const auto eq = p.find('=');
                if (eq == std::string::npos || !planner.params().hasParam(p.substr(0, eq)))
                {
                    std::vector<std::string> names;
                    planner.params().getParamNames(names);
                    std::string known;
                    for (const auto &n : names)
                        known += (known.empty() ? "" : ", ") + n;
                    throw InputError({"--param"}, "'" + p + "': not NAME=VALUE with a parameter of " + strategy + " (known: " + known + ")");
                }
                if (!planner.params().setParam(p.substr(0, eq), p.substr(eq + 1)))
                    throw InputError({"--param"}, "'" + p + "': value rejected by " + strategy);
            }
        }

        /** A solved path is written to `--out`, and called solved only once re-validated at ten times the
            planning resolution by the discrete, conservative checker (independent of the validator that found it). */
        void keepPath(const Environment &env, const ActionSpec &action, const PathPlanningQuery &query,
                      const PlanSettings &run, PlanOutcome &outcome, Phases &phases)
        {
            auto path = std::static_pointer_cast<ompl::geometric::PathGeometric>(query.getSolutionPath());
            outcome.length = path->length();
            outcome.states = path->getStateCount();
            outcome.depth = depthReached(action, query, outcome.usedPlace, *path);
            const PathRevalidation check = revalidatePath(env, action.object, *path, env.motionResolution() / 10.0);
            outcome.revalidated = check.valid;
            outcome.revalidationProblem = check.problem;
            phases.revalidation = check.seconds;
            std::filesystem::create_directories(opt.out);
            outcome.pathFile =
                (std::filesystem::path(opt.out) / (action.id + "_" + run.strategy + "_" + std::to_string(run.seed) + ".path")).string();
            std::ofstream out(outcome.pathFile);
            path->printAsMatrix(out);
            if (!outcome.revalidated)
                outcome.solved = false;
        }

        /** A run property, "0" when the planner did not record it. */
        std::string property(const MultiLevelPlanner &planner, const std::string &key)
        {
            const auto &props = planner.runProperties();
            auto it = props.find(key);
            return it == props.end() ? "0" : it->second;
        }

        void printJson(const ActionSpec &action, const PlanSettings &run, const PathPlanningQuery &query,
                       const MultiLevelPlanner &planner, const PlanOutcome &outcome, const Phases &phases)
        {
            nlohmann::json j;
            j["action"] = action.id;
            j["strategy"] = run.strategy;
            j["planner"] = run.inner;
            j["seed"] = run.seed;
            j["solved"] = outcome.solved;
            j["status"] = outcome.status.asString();
            j["revalidated"] = outcome.revalidated;
            j["revalidation_time"] = phases.revalidation;
            if (!outcome.revalidationProblem.empty())
                j["revalidation_problem"] = outcome.revalidationProblem;
            j["time"] = phases.solve;
            j["samples"] = std::stoull(property(planner, "samples INTEGER"));
            j["collision_checks"] = std::stoull(property(planner, "collision checks INTEGER"));
            j["path_length"] = outcome.length;
            j["path_states"] = outcome.states;
            j["path_file"] = outcome.pathFile;
            if (outcome.depth)
                j["depth_reached"] = *outcome.depth;
            j["goal_place"] = planner.usedGoalPlace().empty() ? query.goalPlace : planner.usedGoalPlace();
            j["steps"] = planner.stepReports();
            j["properties"] = planner.runProperties();
            // Everything from reading the scene to the re-validated path, phase by phase; `time` is solve only.
            j["phases"] = {{"model", phases.model},         {"knowledge", phases.knowledge}, {"query", phases.query},
                           {"planner_setup", phases.setup}, {"solve", phases.solve},         {"revalidation", phases.revalidation},
                           {"total", phases.total}};
            std::cout << j.dump(2) << "\n";
        }

        void printText(const ActionSpec &action, const PlanSettings &run, const PathPlanningQuery &query,
                       const MultiLevelPlanner &planner, const PlanOutcome &outcome, const Phases &phases)
        {
            std::printf("action %s: %s, goal place %s, strategy %s (inner %s), seed %u\n", action.id.c_str(),
                        describeAction(action.identity, action.object, action.reference).c_str(),
                        query.goalPlace.c_str(), run.strategy.c_str(), run.inner.c_str(), run.seed);
            for (const auto &c : query.constraints)
                std::printf("  constraint %s on %s: [%.3f, %.3f, %.3f]\n", c.relation.c_str(), c.element.c_str(),
                            c.worldVector.x(), c.worldVector.y(), c.worldVector.z());
            for (const auto &s : planner.stepReports())
                std::printf("  %s\n", s.c_str());
            if (query.candidates.size() > 1)
                std::printf("  goal place used: %s (of %zu candidates)\n",
                            planner.usedGoalPlace().empty() ? "none" : planner.usedGoalPlace().c_str(), query.candidates.size());
            if (outcome.depth)
                std::printf("  depth reached: the leading point %.3f mm past the opening\n", *outcome.depth * 1e3);
            std::printf("%s in %.3f s: %s samples, %s collision checks", outcome.solved ? "solved" : "NOT solved", phases.solve,
                        property(planner, "samples INTEGER").c_str(), property(planner, "collision checks INTEGER").c_str());
            if (!outcome.pathFile.empty())
                std::printf(", path length %.4f, %zu states, re-validated at 10x resolution: %s, written to %s", outcome.length,
                            outcome.states, outcome.revalidated ? "ok" : ("FAILED: " + outcome.revalidationProblem).c_str(),
                            outcome.pathFile.c_str());
            std::printf("\n");
            std::printf("wall clock %.3f s: model %.3f, knowledge %.3f, query %.3f, planner setup %.3f, solve %.3f, "
                        "re-validation %.3f\n",
                        phases.total, phases.model, phases.knowledge, phases.query, phases.setup, phases.solve,
                        phases.revalidation);
        }
    }  // namespace

    void addPlanCommand(CLI::App &app)
    {
        CLI::App *cmd = app.add_subcommand("plan", "Plan one primitive action of an experiment file");
        cmd->add_option("experiment", opt.experiment, "experiment file (YAML)")->required();
        cmd->add_option("--action", opt.action, "1-based index of the action")->check(CLI::PositiveNumber);
        cmd->add_option("--strategy", opt.strategy, "G, GT, GTS, GO or GTO")->check(CLI::IsMember({"G", "GT", "GTS", "GO", "GTO"}));
        cmd->add_option("--planner", opt.planner, "inner OMPL planner (RRT, RRTConnect, KPIECE1, BITstar, PRM, ...)");
        cmd->add_option("--seed", opt.seed, "random seed (default: the experiment's)")->check(CLI::Range(0LL, 4294967295LL));
        cmd->add_option("--time", opt.time, "time limit in seconds")->check(CLI::PositiveNumber);
        cmd->add_option("--out", opt.out, "directory for the path file");
        cmd->add_flag("--json", opt.json, "print one JSON object");
        cmd->add_flag("--verbose", opt.verbose, "OMPL's informational messages");
        cmd->add_option("--param", opt.params, "a planner parameter NAME=VALUE (repeatable; see the declared parameters)");
    }

    int runPlan()
    {
        ompl::msg::setLogLevel(opt.verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);
        const Experiment exp = loadExperiment(opt.experiment);
        const PlanSettings run = resolveSettings(exp);
        const ActionSpec &action = exp.actions[opt.action - 1];

        Stopwatch clock;
        Phases phases;
        std::shared_ptr<const Environment> env = Environment::load(exp.scenePath);
        phases.model = clock.lap();
        const datalog::KnowledgeBase kb = buildKnowledge(*env, exp.actions, exp.knowledge);
        phases.knowledge = clock.lap();
        auto si = makeSpaceInformation(*env, action.object);
        QueryConstructor ppqc(*env, kb);
        PathPlanningQueryPtr query = ppqc.construct(action, si, run.seed);
        phases.query = clock.lap();

        auto planner = std::make_shared<MultiLevelPlanner>(si, env, run.strategy, strategyOptions(run.strategy));
        planner->setInnerPlanner(run.inner);
        setParams(*planner, run.strategy);
        planner->setProblemDefinition(query);
        planner->setTimeLimit(run.timeLimit);  // the topological strategies share it among several goal places
        planner->setup();
        phases.setup = clock.lap();
        const auto t0 = std::chrono::steady_clock::now();
        PlanOutcome outcome;
        outcome.status = planner->solve(ompl::base::timedPlannerTerminationCondition(run.timeLimit));
        phases.solve = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        outcome.solved = outcome.status == ompl::base::PlannerStatus::EXACT_SOLUTION;
        outcome.usedPlace = planner->usedGoalPlace();
        if (outcome.solved)
            keepPath(*env, action, *query, run, outcome, phases);
        phases.total = clock.total();
        if (opt.json)
            printJson(action, run, *query, *planner, outcome, phases);
        else
            printText(action, run, *query, *planner, outcome, phases);
        return outcome.solved ? 0 : 1;
    }
}  // namespace ompl_semantic::cli
