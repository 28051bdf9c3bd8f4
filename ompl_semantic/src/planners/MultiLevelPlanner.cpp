#include "ompl_semantic/planners/MultiLevelPlanner.h"
#include "ompl_semantic/planners/StopRequest.h"
#include "CandidateRun.h"
#include "ompl_semantic/planners/BoreChain.h"

#include <chrono>
#include <limits>
#include <optional>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "ompl_semantic/corridor/CellCorridor.h"
#include "ompl_semantic/environment/CollisionWorld.h"
#include "ompl_semantic/planners/CountingSampler.h"
#include "ompl_semantic/planners/KeyMotions.h"
#include "ompl_semantic/planners/OmplQuirks.h"
#include "ompl_semantic/planners/PlannerRegistry.h"
#include "ompl_semantic/query/QueryFunnel.h"
#include "ompl_semantic/samplers/KeyConfigurationSampler.h"
#include "ompl_semantic/samplers/OrientationFunnelSampler.h"
#include "ompl_semantic/samplers/RegionSampler.h"

namespace ompl_semantic
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    namespace
    {
        double seconds(std::chrono::steady_clock::time_point since)
        {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
        }

        /** Why an inner planner's step failed, in words a user can act on. */
        std::string innerFailure(const std::string &inner, ob::PlannerStatus status, bool outOfTime)
        {
            if (outOfTime || status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
                return "the inner planner " + inner + " ran out of time" +
                       (status == ob::PlannerStatus::APPROXIMATE_SOLUTION ? " (approximate solution only)" : "");
            return "the inner planner " + inner + " returned " + status.asString();
        }

        unsigned attemptsOrUnlimited(unsigned attempts)
        {
            return attempts == 0 ? std::numeric_limits<unsigned>::max() : attempts;
        }

        /** The query's goal places; a query built by hand may carry only the single-place fields: that place,
            copied into \a own, is the one candidate. */
        const std::vector<GoalCandidate> &candidatesOf(const PathPlanningQuery &q, std::vector<GoalCandidate> &own)
        {
            if (!q.candidates.empty())
                return q.candidates;
            GoalCandidate c;
            c.place = q.goalPlace;
            c.placeIndex = q.goalPlaceIndex;
            c.constraints = q.constraints;
            c.region = q.region;
            c.clearance = q.clearance;
            own.push_back(std::move(c));
            return own;
        }

    }  // namespace

    MultiLevelPlanner::MultiLevelPlanner(const ob::SpaceInformationPtr &si, std::shared_ptr<const Environment> env,
                                         const std::string &name, StrategyOptions options)
      : ob::Planner(si, name), env_(std::move(env)), options_(options), samples_(std::make_shared<std::uint64_t>(0))
    {
        specs_.approximateSolutions = false;
        specs_.directed = true;
        declareParam<std::string>("inner_planner", this, &MultiLevelPlanner::setInnerPlanner,
                                  &MultiLevelPlanner::getInnerPlanner);
        declareParam<double>("range", this, &MultiLevelPlanner::setRange, &MultiLevelPlanner::getRange, "0.:0.001:10.");
        declareParam<double>("goal_bias", this, &MultiLevelPlanner::setGoalBias, &MultiLevelPlanner::getGoalBias,
                             "0.:.05:1.");
        if (options_.funnel)
        {
            declareParam<double>("funnel_radius", this, &MultiLevelPlanner::setFunnelRadius,
                                 &MultiLevelPlanner::getFunnelRadius, "0.:0.01:10.");
            declareParam<double>("funnel_angle_at_radius", this, &MultiLevelPlanner::setFunnelAngleAtRadius,
                                 &MultiLevelPlanner::getFunnelAngleAtRadius, "0.:0.01:3.1416");
            declareParam<double>("funnel_angle_at_goal", this, &MultiLevelPlanner::setFunnelAngleAtGoal,
                                 &MultiLevelPlanner::getFunnelAngleAtGoal, "0.:0.001:3.1416");
            declareParam<std::string>("funnel_profile", this, &MultiLevelPlanner::setFunnelProfile,
                                      &MultiLevelPlanner::getFunnelProfile);
            declareParam<double>("axis_probability", this, &MultiLevelPlanner::setAxisProbability,
                                 &MultiLevelPlanner::getAxisProbability, "0.:.05:1.");
            declareParam<double>("axis_slope", this, &MultiLevelPlanner::setAxisSlope, &MultiLevelPlanner::getAxisSlope,
                                 "0.:.01:1.");
            declareParam<double>("uniform_probability", this, &MultiLevelPlanner::setUniformProbability,
                                 &MultiLevelPlanner::getUniformProbability, "0.:.01:1.");
        }
        if (options_.semanticCosts)
            declareParam<double>("narrow_cost", this, &MultiLevelPlanner::setNarrowCost, &MultiLevelPlanner::getNarrowCost,
                                 "1.:1.:1000.");
        if (options_.topological)
        {
            declareParam<unsigned>("key_attempts", this, &MultiLevelPlanner::setKeyAttempts,
                                   &MultiLevelPlanner::getKeyAttempts, "0:1:100000");
        }
        if (options_.keyConfigurations && options_.funnel)
            declareParam<bool>("corridor", this, &MultiLevelPlanner::setCorridor, &MultiLevelPlanner::getCorridor, "0,1");
        if (options_.topological || options_.funnel)  // the strategies that try several goal places in turn
            declareParam<double>("candidate_time", this, &MultiLevelPlanner::setCandidateTime,
                                 &MultiLevelPlanner::getCandidateTime, "0.:0.1:3600.");
    }

    MultiLevelPlanner::~MultiLevelPlanner() = default;

    void MultiLevelPlanner::setInnerPlanner(const std::string &name)
    {
        if (!plannerRegistry().count(name))
            allocatePlanner(name, si_);  // throws, listing the known planners
        inner_ = name;
    }

    void MultiLevelPlanner::setFunnelProfile(const std::string &p)
    {
        if (p != "linear" && p != "quadratic" && p != "exponential")
            throw ompl::Exception(getName(), "funnel_profile must be linear, quadratic or exponential, not '" + p + "'");
        profile_ = p;
    }

    void MultiLevelPlanner::clear()
    {
        ob::Planner::clear();
        properties_.clear();
        stepReports_.clear();
        usedGoalPlace_.clear();
    }

    ob::PlannerPtr MultiLevelPlanner::makeInner() const
    {
        ob::PlannerPtr p = allocatePlanner(inner_, si_);
        if (range_ > 0.0 && p->params().hasParam("range"))
            p->params().setParam("range", std::to_string(range_));
        if (p->params().hasParam("goal_bias"))
            p->params().setParam("goal_bias", std::to_string(goalBias_));
        return p;
    }

    double MultiLevelPlanner::placeCost(int place) const
    {
        if (!options_.semanticCosts)
            return 1.0;
        auto q = std::dynamic_pointer_cast<PathPlanningQuery>(pdef_);
        const std::string &name = env_->scene().places[place].name;
        double cost = 1.0;
        if (q)
        {
            auto it = q->placeComplexity.find(name);
            if (it != q->placeComplexity.end() && it->second == "narrow")
                cost *= narrowCost_;
            auto jt = q->placeCongestion.find(name);
            if (jt != q->placeCongestion.end())
                cost *= jt->second == "high" ? 4.0 : jt->second == "medium" ? 2.0 : 1.0;
        }
        return cost;
    }

    ob::PlannerStatus MultiLevelPlanner::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        properties_.clear();
        stepReports_.clear();
        usedGoalPlace_.clear();
        *samples_ = 0;
        auto checker = std::dynamic_pointer_cast<SceneValidityChecker>(si_->getStateValidityChecker());
        const std::size_t checks0 = checker ? checker->checks() : 0;
        const auto t0 = std::chrono::steady_clock::now();
        ob::PlannerStatus status = ob::PlannerStatus::UNKNOWN;
        try
        {
            const ob::PlannerTerminationCondition stop = withStopRequest(ptc, timeLimit_);
            InterruptibleChecks interruptible(si_, stop, !drawsUntilValid(*makeInner()));
            status = options_.topological ? solveSteps(stop) : solveDirect(stop);
        }
        catch (...)
        {
            si_->getStateSpace()->clearStateSamplerAllocator();
            throw;
        }
        si_->getStateSpace()->clearStateSamplerAllocator();
        properties_["samples INTEGER"] = std::to_string(*samples_);
        properties_["collision checks INTEGER"] = std::to_string(checker ? checker->checks() - checks0 : 0);
        properties_["strategy time REAL"] = std::to_string(seconds(t0));
        OMPL_INFORM("%s: %s after %.3f s, %llu samples", getName().c_str(), status.asString().c_str(), seconds(t0),
                    static_cast<unsigned long long>(*samples_));
        return status;
    }

    samplers::FunnelSpec MultiLevelPlanner::funnelSpec(const PathPlanningQuery &q) const
    {
        if (!q.candidates.empty())
            return funnelSpec(q, q.candidates.front());
        GoalCandidate c;
        c.region = q.region;
        c.clearance = q.clearance;
        return funnelSpec(q, c);
    }

    samplers::FunnelSpec MultiLevelPlanner::funnelSpec(const PathPlanningQuery &q, const GoalCandidate &goal) const
    {
        FunnelOptions o;
        o.radius = funnelRadius_;
        o.angleAtRadius = angleAtRadius_;
        o.angleAtGoal = angleAtGoal_;
        o.profile = profile_ == "quadratic"     ? samplers::FunnelSpec::Profile::Quadratic
                    : profile_ == "exponential" ? samplers::FunnelSpec::Profile::Exponential
                                                : samplers::FunnelSpec::Profile::Linear;
        o.axisProbability = axisProbability_;
        o.axisSlope = axisSlope_;
        o.uniformProbability = uniformProbability_;
        return funnelSpecFor(q, goal, *env_, o);
    }

    ob::PlannerStatus MultiLevelPlanner::solveDirect(const ob::PlannerTerminationCondition &ptc)
    {
        auto q = std::dynamic_pointer_cast<PathPlanningQuery>(pdef_);
        if (options_.funnel && !q)
            throw ompl::Exception(getName(), "GO needs a PathPlanningQuery problem definition");
        if (options_.funnel && q->candidates.size() > 1)
        {
            // The funnel leads to one hole: with several, GO tries them in rank order as the topological
            // strategies do, each a problem of its own whose goal is that hole alone.
            return tryCandidates(ptc, *q, [this, q](const ob::PlannerTerminationCondition &sub, const GoalCandidate &c,
                                                    const ob::GoalPtr &goal) {
                auto one = std::make_shared<ob::ProblemDefinition>(si_);
                one->addStartState(pdef_->getStartState(0));
                one->setGoal(goal);
                const ob::PlannerStatus status = solveDirectTo(sub, one, funnelSpec(*q, c));
                if (status == ob::PlannerStatus::EXACT_SOLUTION)
                    pdef_->addSolutionPath(one->getSolutionPath(), false, 0.0, getName());
                return status;
            });
        }
        std::optional<samplers::FunnelSpec> spec;
        if (options_.funnel)
            spec = funnelSpec(*q);
        const ob::PlannerStatus status = solveDirectTo(ptc, pdef_, spec);
        // G (and any planner) on several goal places: the path may end in any of them; say which.
        if (q && status == ob::PlannerStatus::EXACT_SOLUTION)
        {
            auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef_->getSolutionPath());
            const int k = path && path->getStateCount() ? q->candidateSatisfiedBy(path->getStates().back()) : -1;
            properties_["goal candidates INTEGER"] = std::to_string(std::max<std::size_t>(q->candidates.size(), 1));
            if (k >= 0)
            {
                const GoalCandidate &c = q->candidates[k];
                properties_["goal rank INTEGER"] = std::to_string(k + 1);
                properties_["goal place index INTEGER"] = std::to_string(c.placeIndex);
                usedGoalPlace_ = c.place;
                if (q->candidates.size() > 1)
                    stepReports_.push_back("the path ends in goal place " + c.place);
            }
            else if (q->candidates.empty())
                usedGoalPlace_ = q->goalPlace;
        }
        return status;
    }

    ob::PlannerStatus MultiLevelPlanner::solveDirectTo(const ob::PlannerTerminationCondition &ptc,
                                                       const ob::ProblemDefinitionPtr &problem,
                                                       const std::optional<samplers::FunnelSpec> &spec)
    {
        const ob::StateSpacePtr space = si_->getStateSpace();
        auto counter = samples_;
        if (spec)
        {
            const std::uint_fast32_t seed = static_cast<std::uint_fast32_t>(rng_.uniformInt(1, 1 << 30));
            auto funnel = samplers::OrientationFunnelSampler::allocator(*spec, seed);
            space->setStateSamplerAllocator([funnel, counter](const ob::StateSpace *s) -> ob::StateSamplerPtr {
                return std::make_shared<CountingSampler>(s, funnel(s), counter);
            });
        }
        else
            space->setStateSamplerAllocator([counter](const ob::StateSpace *s) -> ob::StateSamplerPtr {
                return std::make_shared<CountingSampler>(s, s->allocDefaultStateSampler(), counter);
            });
        ob::PlannerPtr inner = makeInner();
        prepareForOmpl152(*inner, problem);
        inner->setProblemDefinition(problem);
        inner->setup();
        const auto t = std::chrono::steady_clock::now();
        ob::PlannerStatus status = inner->solve(ptc);
        properties_["topological steps INTEGER"] = "1";
        properties_["step 1 time REAL"] = std::to_string(seconds(t));
        properties_["inner planner steps INTEGER"] = "1";
        stepReports_.push_back(status == ob::PlannerStatus::EXACT_SOLUTION
                                   ? "step 1: solved with " + inner_
                                   : "step 1: not solved: " + innerFailure(inner_, status, ptc));
        return status;
    }

    bool MultiLevelPlanner::alignedKey(const InsertionRegion &entry, double clearance,
                                       const ob::PlannerTerminationCondition &ptc, const ob::State *reference,
                                       ob::State *key, std::uint64_t &tries)
    {
        // Aligned as the constraints say, with the leading point just outside the opening.
        const double margin = std::max(2.0 * clearance, 1e-3);
        samplers::BorderSpec spec;
        spec.center = entry.pose(-margin, entry.orientation.targetRotations().front()).translation();
        if (!entry.pointingBody.isZero())
        {
            // The leading point is off the body's axis (a peg on the side of a part): it, not the origin, is drawn
            // on the axis, whatever the roll.
            spec.center = entry.openingCenter - margin * entry.into;
            spec.anchorBody = entry.leadBody;
        }
        spec.normal = entry.into;
        spec.radius = 0.25 * clearance;
        samplers::KeySearchParams kp;
        kp.normalStep = margin;
        kp.normalSteps = 3;
        kp.inPlaneStep = 0.2 * clearance;
        kp.inPlaneSteps = 1;
        samplers::KeyConfigurationSampler keys(si_, spec, entry.orientation, kp);
        keys.setLocalSeed(static_cast<std::uint_fast32_t>(rng_.uniformInt(1, 1 << 30)));
        if (reference)
            keys.setReferenceOrientation(Eigen::Quaterniond(stateToPose(reference).linear()));
        const bool found = keys.sample(key, ptc, attemptsOrUnlimited(keyAttempts_));
        tries = keys.attempts();
        return found;
    }

    bool MultiLevelPlanner::randomKey(const Border &bd, const ob::PlannerTerminationCondition &ptc, ob::State *key,
                                      std::uint64_t &tries)
    {
        // No orientation knowledge: any collision-free configuration with its origin on the border.
        const Eigen::Vector3d u = bd.normal.unitOrthogonal(), v = bd.normal.cross(u);
        const unsigned attempts = attemptsOrUnlimited(keyAttempts_);
        for (tries = 0; tries < attempts && !ptc;)
        {
            ++tries;
            const double r = bd.extent * std::sqrt(rng_.uniform01()), a = rng_.uniformReal(-M_PI, M_PI);
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.translation() = bd.center + r * (std::cos(a) * u + std::sin(a) * v);
            double qd[4];
            rng_.quaternion(qd);
            pose.linear() = Eigen::Quaterniond(qd[3], qd[0], qd[1], qd[2]).normalized().toRotationMatrix();
            poseToState(pose, key);
            if (si_->isValid(key))
                return true;
        }
        return false;
    }

    ob::PlannerStatus MultiLevelPlanner::solveSteps(const ob::PlannerTerminationCondition &ptc)
    {
        auto q = std::dynamic_pointer_cast<PathPlanningQuery>(pdef_);
        if (!q)
            throw ompl::Exception(getName(), "the topological strategies need a PathPlanningQuery problem definition");
        return tryCandidates(ptc, *q, [this, q](const ob::PlannerTerminationCondition &sub, const GoalCandidate &c,
                                                const ob::GoalPtr &goal) { return solveTo(sub, *q, c, goal); });
    }

    double MultiLevelPlanner::candidateShare(std::size_t k, std::size_t n, double elapsed) const
    {
        if (k + 1 == n)
            return 0.0;  // the last has whatever remains
        return candidateTime_ > 0 ? candidateTime_
               : timeLimit_ > 0   ? std::max(0.0, timeLimit_ - elapsed) / static_cast<double>(n - k)
                                  : 1.0;
    }

    ob::PlannerStatus MultiLevelPlanner::tryCandidates(const ob::PlannerTerminationCondition &ptc,
                                                       const PathPlanningQuery &query, const Attempt &attempt)
    {
        std::vector<GoalCandidate> own;
        const std::vector<GoalCandidate> &candidates = candidatesOf(query, own);
        const std::size_t n = candidates.size();
        properties_["goal candidates INTEGER"] = std::to_string(n);
        const auto t0 = std::chrono::steady_clock::now();
        ob::PlannerStatus status = ob::PlannerStatus::UNKNOWN;
        for (std::size_t k = 0; k < n; ++k)
        {
            const GoalCandidate &c = candidates[k];
            const bool last = k + 1 == n;
            const double share = candidateShare(k, n, seconds(t0));
            if (n > 1)
            {
                char budget[48] = "";
                if (!last)
                    std::snprintf(budget, sizeof budget, ", %.3g s", share);
                stepReports_.push_back("goal place " + c.place + " (rank " + std::to_string(k + 1) + " of " +
                                       std::to_string(n) + ")" + budget);
            }
            const auto kept = properties_;
            // The goal of the last step: this place's region alone (the union goal accepts any place).
            ob::GoalPtr goal = c.goal ? ob::GoalPtr(c.goal) : pdef_->getGoal();
            const ob::PlannerTerminationCondition sub =
                last ? ptc : ob::plannerOrTerminationCondition(ptc, ob::timedPlannerTerminationCondition(share));
            status = attempt(sub, c, goal);
            properties_["goal candidates tried INTEGER"] = std::to_string(k + 1);
            if (status == ob::PlannerStatus::EXACT_SOLUTION)
            {
                properties_["goal rank INTEGER"] = std::to_string(k + 1);
                properties_["goal place index INTEGER"] = std::to_string(c.placeIndex);
                usedGoalPlace_ = c.place;
                return status;
            }
            if (ptc || last)
                break;
            // The figures of a failed candidate would be mistaken for those of the next one: keep its words only.
            const std::string tried = properties_["goal candidates tried INTEGER"];
            properties_ = kept;
            properties_["goal candidates tried INTEGER"] = tried;
            stepReports_.push_back("goal place " + c.place + " failed: falling back to " + candidates[k + 1].place);
        }
        return status;
    }

    const corridor::PlaceCellGraph &MultiLevelPlanner::cellGraph(int place)
    {
        std::shared_ptr<const corridor::PlaceCellGraph> &graph = cellGraphs_[place];
        if (!graph)
            graph = std::make_shared<const corridor::PlaceCellGraph>(env_->freeSpace(), env_->scene().workspace, place);
        return *graph;
    }

    void MultiLevelPlanner::addToProperty(const std::string &name, std::size_t value)
    {
        const auto it = properties_.find(name);
        properties_[name] = std::to_string((it == properties_.end() ? 0 : std::stoull(it->second)) + value);
    }

    bool MultiLevelPlanner::keyStep(const ob::PlannerTerminationCondition &ptc, const RigidBody &object, int place,
                                    ob::State *current, const ob::State *key, og::PathGeometric &path,
                                    std::string &report, bool full)
    {
        const ob::StateSpacePtr space = si_->getStateSpace();
        const KeyMotions motions(si_, env_->freeSpace());
        const Eigen::Quaterniond turned(stateToPose(key).linear());
        auto finish = [&](std::vector<const ob::State *> states, const std::string &how) {
            for (const ob::State *s : states)
                path.append(s);
            path.append(key);
            space->copyState(current, key);
            report = how;
            return true;
        };
        // Where the body turns (the place's cells are looked at only when it cannot turn on the spot).
        ob::ScopedState<> turnedStart(space), moved(space);
        const KeyMotions::Turn turn =
            motions.turnOnTheSpot(current, turned, turnedStart.get())
                ? KeyMotions::Turn::OnTheSpot
                : motions.turnAtAFreeCell(ptc, cellGraph(place), current, turned, moved.get(), turnedStart.get());
        if (turn == KeyMotions::Turn::Stopped)
            return false;
        const bool turnFirst = turn != KeyMotions::Turn::None, moveFirst = turn == KeyMotions::Turn::AtAFreeCell;
        std::vector<const ob::State *> prefix;
        std::string how;
        if (moveFirst)
        {
            prefix.push_back(moved.get());
            how = "moved to a free cell, turned there, then ";
        }
        else if (turnFirst)
            how = "turned on the spot, then ";
        if (turnFirst)
            prefix.push_back(turnedStart.get());
        if (turnFirst && si_->checkMotion(turnedStart.get(), key))
            return finish(prefix, how + "straight");
        if ((!turnFirst || full) && si_->checkMotion(current, key))
            return finish({}, "straight");
        if (!options_.funnel || !corridor_ || !full)
            return false;

        // Out of sight (a wall, a roof on the way): the body, turned, follows the centres of the place's free cells.
        corridor::CorridorStats stats;
        const std::vector<Eigen::Vector3d> points =
            motions.corridor(ptc, cellGraph(place), object, turnFirst ? turnedStart.get() : current, key, stats);
        // Summed over the steps of the run that searched a corridor.
        addToProperty("corridor searches INTEGER", stats.searches);
        addToProperty("corridor segment checks INTEGER", stats.segmentChecks);
        addToProperty("corridor point checks INTEGER", stats.pointChecks);
        *samples_ += stats.pointChecks;
        if (points.size() < 2)
            return false;
        addToProperty("corridor steps INTEGER", 1);
        std::vector<ob::ScopedState<>> inner;
        for (std::size_t i = 1; i + 1 < points.size(); ++i)
        {
            inner.emplace_back(space);
            KeyMotions::at(points[i], turned, inner.back().get());
        }
        for (const auto &st : inner)
            prefix.push_back(st.get());
        return finish(prefix, how + "along " + std::to_string(points.size() - 1) +
                                  " straight motions through the free cells of " +
                                  env_->scene().places[static_cast<std::size_t>(place)].name);
    }

    std::vector<MultiLevelPlanner::Step> MultiLevelPlanner::coarsePlan(const PathPlanningQuery &q,
                                                                       const GoalCandidate &target)
    {
        const FreeSpace &fs = env_->freeSpace();
        const std::vector<int> path = fs.topologicalPath(q.start.translation(), q.startPlaceIndex, goalPosition(target.region),
                                                         target.placeIndex, [this](int p) { return placeCost(p); });
        std::vector<Step> steps;
        if (path.empty())
        {
            stepReports_.push_back("coarse plan: the topological graph does not connect " +
                                   env_->scene().places[q.startPlaceIndex].name + " to " + target.place);
            return steps;
        }
        int place = q.startPlaceIndex;
        for (int b : path)
        {
            if (b < 0)
                break;
            steps.push_back({place, b});
            const Border &bd = fs.borders()[b];
            place = bd.placeA == place ? bd.placeB : bd.placeA;
        }
        steps.push_back({target.placeIndex, -1});
        return steps;
    }

    ob::PlannerStatus MultiLevelPlanner::solveTo(const ob::PlannerTerminationCondition &ptc, const PathPlanningQuery &q,
                                                 const GoalCandidate &target, const ob::GoalPtr &targetGoal)
    {
        const std::vector<Step> steps = coarsePlan(q, target);
        if (steps.empty())
            return ob::PlannerStatus::INVALID_GOAL;
        properties_["topological steps INTEGER"] = std::to_string(steps.size());
        CandidateRun run(si_, q, target, targetGoal, *env_->scene().body(q.object));
        for (std::size_t i = 0; i < steps.size(); ++i)
        {
            const ob::PlannerStatus status = step(ptc, run, i, steps[i]);
            if (status != ob::PlannerStatus::EXACT_SOLUTION)
                return status;
        }
        properties_["key configurations found INTEGER"] = std::to_string(run.keysFound);
        properties_["inner planner steps INTEGER"] = std::to_string(run.innerSteps);
        pdef_->addSolutionPath(run.path, false, 0.0, getName());
        return ob::PlannerStatus::EXACT_SOLUTION;
    }

    ob::PlannerStatus MultiLevelPlanner::step(const ob::PlannerTerminationCondition &ptc, CandidateRun &run,
                                              std::size_t i, const Step &st)
    {
        const std::string label = "step " + std::to_string(i + 1);
        const auto t = std::chrono::steady_clock::now();
        std::string tried;  // the ways tried before the one that made the step (or failed last)
        auto done = [&](const std::string &how) {
            properties_[label + " time REAL"] = std::to_string(seconds(t));
            stepReports_.push_back(label + ": " + tried + how);
            return ob::PlannerStatus(ob::PlannerStatus::EXACT_SOLUTION);
        };
        auto fail = [&](const std::string &why, ob::PlannerStatus status) {
            properties_["failed step INTEGER"] = std::to_string(i + 1);
            properties_[label + " time REAL"] = std::to_string(seconds(t));
            stepReports_.push_back(label + ": " + tried + why);
            return ptc ? ob::PlannerStatus(ob::PlannerStatus::TIMEOUT) : status;
        };
        // The step's goal: past the far opening of the through hole being crossed, a key configuration at the
        // border, or (the last step) the goal region.
        ob::GoalPtr goal = run.targetGoal;
        std::string words;
        if (st.border >= 0)
        {
            ob::ScopedState<> key(si_->getStateSpace());
            const bool crossing = run.entry && run.entry->passage && run.entry->passage->placeIndex == st.place;
            StepGoal found =
                crossing ? crossingGoal(run, st, key.get(), words) : borderKey(ptc, run, i, st, key.get(), words);
            if (found == StepGoal::Failed && crossing && !ptc)
            {
                // Impossible as posed (issue 22): the next way, a key configuration at the border for the motions below.
                tried = words + "; tried next: ";
                found = borderKey(ptc, run, i, st, key.get(), words);
            }
            if (found == StepGoal::Reached)
                return done(words);
            if (found == StepGoal::Failed)
                return fail(words, ob::PlannerStatus::ABORT);
            goal = std::make_shared<ob::GoalState>(si_);
            goal->as<ob::GoalState>()->setState(key);
            goal->as<ob::GoalState>()->setThreshold(1e-9);
        }
        // Drawn here whether or not the step needs the inner planner, so that a seed gives the same path as
        // before the region was built only for the inner planner.
        const std::uint_fast32_t seed = static_cast<std::uint_fast32_t>(rng_.uniformInt(1, 1 << 30));
        if (options_.keyConfigurations && st.border >= 0)
        {
            // The key configuration may be in plain sight, or out of sight behind a wall; beyond a chain of coaxial
            // bores (issue 22), which is tried before the corridor.
            const ob::State *key = goal->as<ob::GoalState>()->getState();
            const std::string at = " to the key configuration at border " + env_->freeSpace().borders()[st.border].name;
            int chained = -1;
            const InsertionRegion *chain = chainEntry(run, st, chained);
            if (keyStep(ptc, run.object, st.place, run.current.get(), key, *run.path, words, !chain))
                return done(words + at);
            if (chain && (chainStep(ptc, run, st, *chain, chained, key, words, tried) ||
                          keyStep(ptc, run.object, st.place, run.current.get(), key, *run.path, words)))
                return done(words + at);
        }
        if (options_.keyConfigurations && st.border < 0)
        {
            // From a key configuration the insertion is a straight motion along the hole's axis: try it first.
            ob::ScopedState<> end(si_->getStateSpace());
            if (KeyMotions(si_, env_->freeSpace()).straightInsertion(ptc, run.current.get(), run.target.region, *goal, end.get()))
            {
                run.path->append(end.get());
                const char *how = run.q.action.identity == "extract" ? "straight withdrawal into " : "straight insertion into ";
                return done(how + run.target.place + " from the key configuration");
            }
        }
        const ob::PlannerStatus status = innerStep(ptc, run, st, goal, seed, words);
        return status == ob::PlannerStatus::EXACT_SOLUTION ? done(words) : fail(words, status);
    }

    MultiLevelPlanner::StepGoal MultiLevelPlanner::crossingGoal(CandidateRun &run, const Step &st, ob::State *key,
                                                                std::string &words)
    {
        // Crossing a through hole entered aligned: straight along its axis until the whole object is past the far
        // opening, with the checks of the final insertion.
        const Border &bd = env_->freeSpace().borders()[st.border];
        const planner_detail::ThroughHoleEntry in = *run.entry;
        run.entry.reset();
        const Eigen::Quaterniond rotation(stateToPose(run.current.get()).linear());
        if (!KeyMotions(si_, env_->freeSpace()).pastFarOpening(in.region, *in.passage, run.objectLength, rotation, key))
        {
            words = "crossing " + in.passage->place + ": every configuration just past its far opening " + bd.name +
                    " is in collision; ";
            std::string more;  // issue 22: the next bore nearer than the object is long: straight on into it
            const bool on = BoreChain(si_, env_->scene())
                                .continueInto(in.region, in.passage->placeIndex, in.passage->length, *run.path,
                                              run.current.get(), more);
            words += (on ? "then " : "the bore chain: ") + more;
            return on ? StepGoal::Reached : StepGoal::Failed;
        }
        if (!si_->checkMotion(run.current.get(), key))
            return StepGoal::Found;
        run.path->append(key);
        si_->getStateSpace()->copyState(run.current.get(), key);
        words = "straight through " + in.passage->place + " along its axis, out of " + bd.name;
        return StepGoal::Reached;
    }

    MultiLevelPlanner::StepGoal MultiLevelPlanner::borderKey(const ob::PlannerTerminationCondition &ptc, CandidateRun &run,
                                                             std::size_t i, const Step &st, ob::State *key,
                                                             std::string &words)
    {
        const Border &bd = env_->freeSpace().borders()[st.border];
        const int next = bd.placeA == st.place ? bd.placeB : bd.placeA;
        const PassageSpec *passage = run.q.passage(next);
        bool found = false;
        std::uint64_t tries = 0;
        // Aligned at the opening of the goal hole or of a through hole the rules constrain; else of random orientation.
        const bool aligned = options_.keyConfigurations && bd.opening && (next == run.target.placeIndex || passage);
        if (aligned && next == run.target.placeIndex && run.q.action.identity == "extract" &&
            KeyMotions(si_, env_->freeSpace()).withdrawalKey(run.current.get(), run.target.region,
                                                             std::max(2.0 * run.clearance, 1e-3), key))
            found = (tries = 1) > 0;  // the straight withdrawal's own key: where the object is, short of the opening
        else if (aligned && next == run.target.placeIndex)
            found = alignedKey(run.target.region, run.clearance, ptc, run.current.get(), key, tries);
        else if (aligned)
        {
            run.entry = planner_detail::throughHoleEntry(bd, next, *passage, run.target.region);
            found = alignedKey(run.entry->region, std::max(passage->clearance, 1e-5), ptc, run.current.get(), key, tries);
        }
        else
            found = randomKey(bd, ptc, key, tries);
        properties_["key configuration " + std::to_string(i + 1) + " found BOOLEAN"] = found ? "1" : "0";
        // Each try is a configuration drawn (and checked): it counts as a sample, as the tree's do.
        properties_["key configuration " + std::to_string(i + 1) + " tries INTEGER"] = std::to_string(tries);
        *samples_ += tries;
        if (!found)
        {
            words = "no collision-free " + std::string(aligned ? "aligned " : "") + "configuration found at border " +
                    bd.name + " in " + std::to_string(tries) + " tries" + (ptc ? " (time limit)" : " (key_attempts)");
            return StepGoal::Failed;
        }
        ++run.keysFound;
        return StepGoal::Found;
    }

    ob::StateSamplerAllocator MultiLevelPlanner::placeSampler(const CandidateRun &run, const Step &st,
                                                              std::uint_fast32_t seed) const
    {
        // The inner planner samples in the place crossed: a box per free cell of it, built only now (the open
        // space above a board of a thousand holes has tens of thousands of cells, and the straight motions
        // above usually make the step without it).
        const FreeSpace &fs = env_->freeSpace();
        const bool goalStep = st.border < 0;
        samplers::RegionSpec region;
        samplers::Place sp;
        // For the goal place, the cells bound the object's leading point; shift them to bound its origin.
        const InsertionRegion &goal = run.target.region;
        Eigen::Vector3d shift = Eigen::Vector3d::Zero();
        if (goalStep)
            shift = goal.pointingBody.isZero() ? Eigen::Vector3d(-(goal.into * goal.leadBody.norm()))
                                               : Eigen::Vector3d(-(goal.orientation.targetRotations().front() * goal.leadBody));
        for (int c : fs.placeCells(st.place))
            sp.cells.push_back({fs.cells()[c].box.min() + shift, fs.cells()[c].box.max() + shift});
        region.places.push_back(std::move(sp));
        region.fallbackProbability = goalStep ? 0.02 : 0.05;
        if (options_.funnel)
            region.orientation = funnelSpec(run.q, run.target);  // the region sampler uses its orientation part only
        ob::StateSamplerAllocator alloc;
        if (region.places.front().cells.empty())
            alloc = [](const ob::StateSpace *s) { return s->allocDefaultStateSampler(); };
        else
            alloc = samplers::RegionSampler::allocator(std::move(region), seed);
        auto counter = samples_;
        return [alloc, counter](const ob::StateSpace *s) -> ob::StateSamplerPtr {
            return std::make_shared<CountingSampler>(s, alloc(s), counter);
        };
    }

    ob::PlannerStatus MultiLevelPlanner::innerStep(const ob::PlannerTerminationCondition &ptc, CandidateRun &run,
                                                   const Step &st, const ob::GoalPtr &goal, std::uint_fast32_t seed,
                                                   std::string &words)
    {
        const ob::StateSpacePtr space = si_->getStateSpace();
        space->setStateSamplerAllocator(placeSampler(run, st, seed));
        auto sub = std::make_shared<ob::ProblemDefinition>(si_);
        sub->addStartState(run.current.get());
        sub->setGoal(goal);
        ob::PlannerPtr inner = makeInner();
        prepareForOmpl152(*inner, sub);
        inner->setProblemDefinition(sub);
        inner->setup();
        properties_["inner planner steps INTEGER"] = std::to_string(++run.innerSteps);
        const ob::PlannerStatus status = inner->solve(ptc);
        const std::string &crossed = env_->scene().places[st.place].name;
        const std::string where = st.border >= 0 ? "border " + env_->freeSpace().borders()[st.border].name
                                                 : "the goal region in " + run.target.place;
        if (status != ob::PlannerStatus::EXACT_SOLUTION)
        {
            words = "crossing " + crossed + " to " + where + ": " + innerFailure(inner_, status, ptc);
            return status;
        }
        auto stepPath = std::static_pointer_cast<og::PathGeometric>(sub->getSolutionPath());
        for (std::size_t k = 1; k < stepPath->getStateCount(); ++k)
            run.path->append(stepPath->getState(k));
        space->copyState(run.current.get(), stepPath->getStates().back());
        words = "crossed " + crossed + " to " + where + " with " + inner_ + " (" +
                std::to_string(stepPath->getStateCount()) + " states)";
        return status;
    }

    void MultiLevelPlanner::getPlannerData(ob::PlannerData &data) const
    {
        ob::Planner::getPlannerData(data);
        for (const auto &kv : properties_)
            data.properties[kv.first] = kv.second;
        if (pdef_ && pdef_->hasExactSolution())
        {
            auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef_->getSolutionPath());
            if (path)
                for (std::size_t k = 0; k + 1 < path->getStateCount(); ++k)
                    data.addEdge(ob::PlannerDataVertex(path->getState(k)), ob::PlannerDataVertex(path->getState(k + 1)));
        }
    }
}  // namespace ompl_semantic
