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
        const std::uint32_t seed = opt.seed >= 0 ? static_cast<std::uint32_t>(opt.seed) : exp.seed;
        // Must precede every RNG the process creates, or runs are not reproducible.
        ompl::RNG::setSeed(seed);
        if (opt.action < 1 || opt.action > static_cast<int>(exp.actions.size()))
            throw InputError({exp.file}, "--action " + std::to_string(opt.action) + ": the experiment has " +
                                             std::to_string(exp.actions.size()) + " action(s)");
        const ActionSpec &action = exp.actions[opt.action - 1];
        const std::string strategy = opt.strategy.empty() ? exp.strategy : opt.strategy;
        const std::string inner = opt.planner.empty() ? exp.planner : opt.planner;
        const double timeLimit = opt.time > 0 ? opt.time : exp.time;
        if (!plannerRegistry().count(inner))
        {
            try
            {
                allocatePlanner(inner, nullptr);
            }
            catch (const std::invalid_argument &e)
            {
                throw InputError({exp.file}, e.what());
            }
        }

        // The phases of the whole time a user waits (seconds, wall clock): what `--json` reports as "phases".
        const auto wait0 = std::chrono::steady_clock::now();
        auto lap = [last = wait0]() mutable {
            const auto now = std::chrono::steady_clock::now();
            const double s = std::chrono::duration<double>(now - last).count();
            last = now;
            return s;
        };
        std::shared_ptr<const Environment> env = Environment::load(exp.scenePath);
        const double modelTime = lap();
        const datalog::KnowledgeBase kb = buildKnowledge(*env, exp.actions, exp.knowledge);
        const double knowledgeTime = lap();
        auto si = makeSpaceInformation(*env, action.object);
        QueryConstructor ppqc(*env, kb);
        PathPlanningQueryPtr query = ppqc.construct(action, si, seed);
        const double queryTime = lap();

        auto planner = std::make_shared<MultiLevelPlanner>(si, env, strategy, strategyOptions(strategy));
        planner->setInnerPlanner(inner);
        for (const auto &p : opt.params)
        {
            const auto eq = p.find('=');
            if (eq == std::string::npos || !planner->params().hasParam(p.substr(0, eq)))
            {
                std::vector<std::string> names;
                planner->params().getParamNames(names);
                std::string known;
                for (const auto &n : names)
                    known += (known.empty() ? "" : ", ") + n;
                throw InputError({"--param"}, "'" + p + "': not NAME=VALUE with a parameter of " + strategy + " (known: " + known + ")");
            }
            if (!planner->params().setParam(p.substr(0, eq), p.substr(eq + 1)))
                throw InputError({"--param"}, "'" + p + "': value rejected by " + strategy);
        }
        planner->setProblemDefinition(query);
        planner->setTimeLimit(timeLimit);  // the topological strategies share it among several goal places
        planner->setup();
        const double setupTime = lap();
        const auto t0 = std::chrono::steady_clock::now();
        const ompl::base::PlannerStatus status = planner->solve(ompl::base::timedPlannerTerminationCondition(timeLimit));
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        bool solved = status == ompl::base::PlannerStatus::EXACT_SOLUTION;

        // Re-validate the path at ten times the planning resolution before calling it solved.
        std::string pathFile;
        double length = 0.0;
        bool revalidated = false;
        std::string revalidationProblem;
        double revalidationTime = 0.0;
        std::size_t states = 0;
        if (solved)
        {
            auto path = std::static_pointer_cast<ompl::geometric::PathGeometric>(query->getSolutionPath());
            length = path->length();
            states = path->getStateCount();
            // Independent of the validator that found the path: the discrete, conservative one at 10x resolution.
            const PathRevalidation check = revalidatePath(*env, action.object, *path, env->motionResolution() / 10.0);
            revalidated = check.valid;
            revalidationProblem = check.problem;
            revalidationTime = check.seconds;
            std::filesystem::create_directories(opt.out);
            pathFile = (std::filesystem::path(opt.out) / (action.id + "_" + strategy + "_" + std::to_string(seed) + ".path")).string();
            std::ofstream out(pathFile);
            path->printAsMatrix(out);
            if (!revalidated)
                solved = false;
        }
        const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - wait0).count();
        const auto &props = planner->runProperties();
        auto prop = [&](const std::string &k) -> std::string {
            auto it = props.find(k);
            return it == props.end() ? "0" : it->second;
        };
        if (opt.json)
        {
            nlohmann::json j;
            j["action"] = action.id;
            j["strategy"] = strategy;
            j["planner"] = inner;
            j["seed"] = seed;
            j["solved"] = solved;
            j["status"] = status.asString();
            j["revalidated"] = revalidated;
            j["revalidation_time"] = revalidationTime;
            if (!revalidationProblem.empty())
                j["revalidation_problem"] = revalidationProblem;
            j["time"] = elapsed;
            j["samples"] = std::stoull(prop("samples INTEGER"));
            j["collision_checks"] = std::stoull(prop("collision checks INTEGER"));
            j["path_length"] = length;
            j["path_states"] = states;
            j["path_file"] = pathFile;
            j["goal_place"] = planner->usedGoalPlace().empty() ? query->goalPlace : planner->usedGoalPlace();
            j["steps"] = planner->stepReports();
            j["properties"] = props;
            // Everything from reading the scene to the re-validated path, phase by phase; `time` is solve only.
            j["phases"] = {{"model", modelTime},         {"knowledge", knowledgeTime}, {"query", queryTime},
                           {"planner_setup", setupTime}, {"solve", elapsed},           {"revalidation", revalidationTime},
                           {"total", total}};
            std::cout << j.dump(2) << "\n";
        }
        else
        {
            std::printf("action %s: %s %s into %s, goal place %s, strategy %s (inner %s), seed %u\n", action.id.c_str(),
                        action.identity.c_str(), action.object.c_str(), action.reference.c_str(), query->goalPlace.c_str(),
                        strategy.c_str(), inner.c_str(), seed);
            for (const auto &c : query->constraints)
                std::printf("  constraint %s on %s: [%.3f, %.3f, %.3f]\n", c.relation.c_str(), c.element.c_str(),
                            c.worldVector.x(), c.worldVector.y(), c.worldVector.z());
            for (const auto &s : planner->stepReports())
                std::printf("  %s\n", s.c_str());
            if (query->candidates.size() > 1)
                std::printf("  goal place used: %s (of %zu candidates)\n",
                            planner->usedGoalPlace().empty() ? "none" : planner->usedGoalPlace().c_str(),
                            query->candidates.size());
            std::printf("%s in %.3f s: %s samples, %s collision checks", solved ? "solved" : "NOT solved", elapsed,
                        prop("samples INTEGER").c_str(), prop("collision checks INTEGER").c_str());
            if (!pathFile.empty())
                std::printf(", path length %.4f, %zu states, re-validated at 10x resolution: %s, written to %s", length,
                            states, revalidated ? "ok" : ("FAILED: " + revalidationProblem).c_str(), pathFile.c_str());
            std::printf("\n");
            std::printf("wall clock %.3f s: model %.3f, knowledge %.3f, query %.3f, planner setup %.3f, solve %.3f, "
                        "re-validation %.3f\n",
                        total, modelTime, knowledgeTime, queryTime, setupTime, elapsed, revalidationTime);
        }
        return solved ? 0 : 1;
    }
}  // namespace ompl_semantic::cli
