#include "ompl_semantic/tasks/ActionRun.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_semantic/planners/MultiLevelPlanner.h"
#include "ompl_semantic/planners/StockPlanner.h"
#include "ompl_semantic/query/QueryConstructor.h"
#include "ompl_semantic/validators/SweptMotionValidator.h"

namespace ompl_semantic::tasks
{
    namespace
    {
        using Clock = std::chrono::steady_clock;

        double since(Clock::time_point t0)
        {
            return std::chrono::duration<double>(Clock::now() - t0).count();
        }

        /** OMPL's seed generator, set again: every RNG made from here on follows \a seed. OMPL logs this as an error
            once an RNG exists; here it is what is meant, so the message is silenced. */
        void seedOmpl(std::uint32_t seed)
        {
            const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            ompl::RNG::setSeed(seed);
            ompl::msg::setLogLevel(level);
        }

        /** The smallest distance to the obstacles at the path's poses and at the midpoints of its motions; a long
            path is sampled at about 200 poses. */
        double smallestClearance(const Environment &env, const std::string &object, const std::vector<Eigen::Isometry3d> &poses)
        {
            const auto world = env.collisionWorld(object);
            const std::size_t stride = std::max<std::size_t>(1, poses.size() / 100);
            double best = INFINITY;
            for (std::size_t i = 0; i < poses.size(); i += stride)
            {
                best = std::min(best, world->distance(poses[i]));
                if (i + 1 < poses.size())
                {
                    Eigen::Isometry3d mid = Eigen::Isometry3d::Identity();
                    mid.translation() = 0.5 * (poses[i].translation() + poses[i + 1].translation());
                    mid.linear() = Eigen::Quaterniond(poses[i].linear())
                                       .slerp(0.5, Eigen::Quaterniond(poses[i + 1].linear()))
                                       .toRotationMatrix();
                    best = std::min(best, world->distance(mid));
                }
            }
            return best;
        }

        /** The names of the borders of the topological path to the goal place the planner used. */
        std::vector<std::string> bordersTaken(const Environment &env, const PathPlanningQuery &query, const std::string &used)
        {
            std::vector<std::string> out;
            for (const auto &c : query.candidates)
                if (c.place == used)
                    for (int b : c.topologicalPath)
                        if (b >= 0)
                            out.push_back(env.freeSpace().borders()[static_cast<std::size_t>(b)].name);
            return out;
        }

        /** The query of the action, or the refusal in \a out (status "refused", the rules' message and explanation). */
        PathPlanningQueryPtr buildQuery(const Environment &env, const ActionSpec &action, const PlanSettings &settings,
                                        std::uint32_t seed, ompl::base::SpaceInformationPtr &si, ActionOutcome &out)
        {
            auto t = Clock::now();
            try
            {
                const datalog::KnowledgeBase kb = buildKnowledge(env, {action}, settings.knowledge);
                out.knowledgeTime = since(t);
                t = Clock::now();
                si = makeSpaceInformation(env, action.object);
                try
                {
                    PathPlanningQueryPtr q = QueryConstructor(env, kb).construct(action, si, seed);
                    out.queryTime = since(t);
                    return q;
                }
                catch (const InputError &e)
                {
                    out.failure = e.what();
                    for (const auto &row : kb.query("goal_place(" + action.id + ", ?p)"))
                        out.proof += kb.why("goal_place(" + action.id + ", " + row[0].second.str() + ")");
                }
            }
            catch (const InputError &e)
            {
                out.failure = e.what();
            }
            out.status = "refused";
            out.queryTime = since(t);
            return nullptr;
        }

        /** The planner of one action: the settings' own maker's, or the strategy with its inner planner; with the
            settings' time limit either way. */
        ompl::base::PlannerPtr makePlanner(const ompl::base::SpaceInformationPtr &si,
                                           const std::shared_ptr<const Environment> &env, const PlanSettings &settings)
        {
            if (!settings.makePlanner)
            {
                auto ml = std::make_shared<MultiLevelPlanner>(si, env, settings.strategy, strategyOptions(settings.strategy));
                ml->setInnerPlanner(settings.planner);
                ml->setTimeLimit(settings.time);
                return ml;
            }
            ompl::base::PlannerPtr planner = settings.makePlanner(si, env);
            if (const auto ml = std::dynamic_pointer_cast<MultiLevelPlanner>(planner))
                ml->setTimeLimit(settings.time);
            else if (const auto stock = std::dynamic_pointer_cast<StockPlanner>(planner))
                stock->setTimeLimit(settings.time);
            return planner;
        }

        /** Re-validation, length, clearance and poses of a solved run's path. */
        void recordPath(const Environment &env, const ActionSpec &action, const ompl::geometric::PathGeometric &path,
                        ActionOutcome &out)
        {
            const PathRevalidation check = revalidatePath(env, action.object, path, env.motionResolution() / 10.0);
            out.revalidationTime = check.seconds;
            out.pathLength = path.length();
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
                out.path.push_back(stateToPose(path.getState(i)));
            out.minClearance = smallestClearance(env, action.object, out.path);
            out.solved = check.valid;
            out.status = check.valid ? "solved" : "not re-validated";
            if (!check.valid)
                out.failure = "the path failed the re-validation at 10x the planning resolution: " + check.problem;
        }
    }  // namespace

    ActionOutcome planAction(const std::shared_ptr<const Environment> &env, const ActionSpec &action,
                             const PlanSettings &settings, std::uint32_t seed)
    {
        ActionOutcome out;
        out.action = action.id;
        out.identity = action.identity;
        out.object = action.object;
        out.seed = seed;
        seedOmpl(seed);
        ompl::base::SpaceInformationPtr si;
        const PathPlanningQueryPtr query = buildQuery(*env, action, settings, seed, si, out);
        if (!query)
            return out;
        out.proof = query->goalPlaceProof;

        const ompl::base::PlannerPtr planner = makePlanner(si, env, settings);
        planner->setProblemDefinition(query);
        planner->setup();
        const auto t = Clock::now();
        const ompl::base::PlannerStatus status =
            planner->solve(ompl::base::timedPlannerTerminationCondition(settings.time));
        out.solveTime = since(t);
        out.goalPlace = query->goalPlace;
        if (const auto ml = std::dynamic_pointer_cast<MultiLevelPlanner>(planner))
        {
            out.steps = ml->stepReports();
            out.properties = ml->runProperties();
            if (!ml->usedGoalPlace().empty())
                out.goalPlace = ml->usedGoalPlace();
        }
        out.borders = bordersTaken(*env, *query, out.goalPlace);
        if (status != ompl::base::PlannerStatus::EXACT_SOLUTION)
        {
            out.status = "not solved (" + status.asString() + ")";
            // A stock planner reports no steps: say what its status means for the task.
            char limit[64];
            std::snprintf(limit, sizeof limit, "%g", settings.time);
            out.failure = out.steps.empty() ? "no exact solution in " + std::string(limit) + " s (" + status.asString() + ")"
                                            : out.steps.back();
            return out;
        }
        recordPath(*env, action, *std::static_pointer_cast<ompl::geometric::PathGeometric>(query->getSolutionPath()), out);
        return out;
    }
}  // namespace ompl_semantic::tasks
