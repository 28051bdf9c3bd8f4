#include "ompl_semantic/planners/MultiLevelPlanner.h"
#include "ompl_semantic/planners/StopRequest.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "ompl_semantic/environment/CollisionWorld.h"
#include "ompl_semantic/planners/CountingSampler.h"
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
    }  // namespace

    StrategyOptions strategyOptions(const std::string &strategy)
    {
        if (strategy == "G")
            return {};
        if (strategy == "GT")
            return {true, false, false, false};
        if (strategy == "GTS")
            return {true, true, false, false};
        if (strategy == "GO")
            return {false, false, true, false};
        if (strategy == "GTO")
            return {true, true, true, true};
        throw std::invalid_argument("unknown strategy '" + strategy + "' (known: G, GT, GTS, GO, GTO)");
    }

    ob::PlannerPtr allocateStrategy(const std::string &strategy, const ob::SpaceInformationPtr &si,
                                    std::shared_ptr<const Environment> env)
    {
        return std::make_shared<MultiLevelPlanner>(si, std::move(env), strategy, strategyOptions(strategy));
    }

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
            declareParam<unsigned>("key_attempts", this, &MultiLevelPlanner::setKeyAttempts,
                                   &MultiLevelPlanner::getKeyAttempts, "1:1:100000");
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
        return funnelSpecFor(q, *env_, o);
    }

    ob::PlannerStatus MultiLevelPlanner::solveDirect(const ob::PlannerTerminationCondition &ptc)
    {
        const ob::StateSpacePtr space = si_->getStateSpace();
        auto counter = samples_;
        if (options_.funnel)
        {
            auto q = std::dynamic_pointer_cast<PathPlanningQuery>(pdef_);
            if (!q)
                throw ompl::Exception(getName(), "GO needs a PathPlanningQuery problem definition");
            const samplers::FunnelSpec spec = funnelSpec(*q);
            const std::uint_fast32_t seed = static_cast<std::uint_fast32_t>(rng_.uniformInt(1, 1 << 30));
            auto funnel = samplers::OrientationFunnelSampler::allocator(spec, seed);
            space->setStateSamplerAllocator([funnel, counter](const ob::StateSpace *s) -> ob::StateSamplerPtr {
                return std::make_shared<CountingSampler>(s, funnel(s), counter);
            });
        }
        else
            space->setStateSamplerAllocator([counter](const ob::StateSpace *s) -> ob::StateSamplerPtr {
                return std::make_shared<CountingSampler>(s, s->allocDefaultStateSampler(), counter);
            });
        ob::PlannerPtr inner = makeInner();
        prepareForOmpl152(*inner, pdef_);
        inner->setProblemDefinition(pdef_);
        inner->setup();
        const auto t = std::chrono::steady_clock::now();
        ob::PlannerStatus status = inner->solve(ptc);
        properties_["topological steps INTEGER"] = "1";
        properties_["step 1 time REAL"] = std::to_string(seconds(t));
        stepReports_.push_back(std::string("step 1: ") + (status ? "solved" : "failed") + " with " + inner_);
        return status;
    }

    ob::PlannerStatus MultiLevelPlanner::solveSteps(const ob::PlannerTerminationCondition &ptc)
    {
        auto q = std::dynamic_pointer_cast<PathPlanningQuery>(pdef_);
        if (!q)
            throw ompl::Exception(getName(), "the topological strategies need a PathPlanningQuery problem definition");
        const Scene &scene = env_->scene();
        const FreeSpace &fs = env_->freeSpace();
        const ob::StateSpacePtr space = si_->getStateSpace();
        auto counter = samples_;

        const auto targets = q->region.orientation.targetRotations();
        const Eigen::Vector3d goalPos = goalPosition(*q);
        const std::vector<int> path = fs.topologicalPath(q->start.translation(), q->startPlaceIndex, goalPos,
                                                         q->goalPlaceIndex, [this](int p) { return placeCost(p); });
        if (path.empty())
        {
            stepReports_.push_back("coarse plan: the topological graph does not connect " +
                                   scene.places[q->startPlaceIndex].name + " to " + q->goalPlace);
            return ob::PlannerStatus::INVALID_GOAL;
        }
        std::vector<Step> steps;
        int place = q->startPlaceIndex;
        for (int b : path)
        {
            if (b < 0)
                break;
            steps.push_back({place, b});
            const Border &bd = fs.borders()[b];
            place = bd.placeA == place ? bd.placeB : bd.placeA;
        }
        steps.push_back({q->goalPlaceIndex, -1});
        properties_["topological steps INTEGER"] = std::to_string(steps.size());

        auto result = std::make_shared<og::PathGeometric>(si_, pdef_->getStartState(0));
        ob::ScopedState<> current(space);
        space->copyState(current.get(), pdef_->getStartState(0));
        int keysFound = 0;
        const double clearance = std::max(q->clearance, 1e-5);

        for (std::size_t i = 0; i < steps.size(); ++i)
        {
            const Step &st = steps[i];
            const std::string label = "step " + std::to_string(i + 1);
            const auto t = std::chrono::steady_clock::now();
            // Step goal.
            ob::GoalPtr goal;
            if (st.border < 0)
                goal = pdef_->getGoal();
            else
            {
                const Border &bd = fs.borders()[st.border];
                ob::ScopedState<> key(space);
                bool found = false;
                std::uint64_t tries = 0;
                if (options_.keyConfigurations && bd.opening && bd.placeB == q->goalPlaceIndex)
                {
                    // Key configuration: aligned as the constraints say, leading point just outside the opening.
                    const double margin = std::max(2.0 * clearance, 1e-3);
                    samplers::BorderSpec spec;
                    spec.center = q->region.pose(-margin, targets.front()).translation();
                    spec.normal = q->region.into;
                    spec.radius = 0.25 * clearance;
                    samplers::KeySearchParams kp;
                    kp.normalStep = margin;
                    kp.normalSteps = 3;
                    kp.inPlaneStep = 0.2 * clearance;
                    kp.inPlaneSteps = 1;
                    samplers::KeyConfigurationSampler keys(si_, spec, q->region.orientation, kp);
                    keys.setLocalSeed(static_cast<std::uint_fast32_t>(rng_.uniformInt(1, 1 << 30)));
                    found = keys.sample(key.get(), ptc, keyAttempts_);
                    tries = keys.attempts();
                }
                else
                {
                    // No orientation knowledge: any collision-free configuration with its origin on the border.
                    ompl::RNG &rng = rng_;
                    Eigen::Vector3d u = bd.normal.unitOrthogonal(), v = bd.normal.cross(u);
                    for (unsigned k = 0; k < keyAttempts_ && !ptc && !found; ++k, ++tries)
                    {
                        const double r = bd.extent * std::sqrt(rng.uniform01()), a = rng.uniformReal(-M_PI, M_PI);
                        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
                        pose.translation() = bd.center + r * (std::cos(a) * u + std::sin(a) * v);
                        double qd[4];
                        rng.quaternion(qd);
                        pose.linear() = Eigen::Quaterniond(qd[3], qd[0], qd[1], qd[2]).normalized().toRotationMatrix();
                        poseToState(pose, key.get());
                        found = si_->isValid(key.get());
                    }
                }
                properties_["key configuration " + std::to_string(i + 1) + " found BOOLEAN"] = found ? "1" : "0";
                // Each try is a configuration drawn (and checked): it counts as a sample, as the tree's do.
                properties_["key configuration " + std::to_string(i + 1) + " tries INTEGER"] = std::to_string(tries);
                *samples_ += tries;
                if (!found)
                {
                    properties_["failed step INTEGER"] = std::to_string(i + 1);
                    properties_[label + " time REAL"] = std::to_string(seconds(t));
                    stepReports_.push_back(label + ": no configuration found at border " + bd.name + " after " +
                                           std::to_string(tries) + " tries" + (ptc ? " (time limit)" : ""));
                    return ptc ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
                }
                ++keysFound;
                goal = std::make_shared<ob::GoalState>(si_);
                goal->as<ob::GoalState>()->setState(key);
                goal->as<ob::GoalState>()->setThreshold(1e-9);
            }
            // Sampling restricted to the place crossed.
            samplers::RegionSpec region;
            samplers::Place sp;
            const bool goalStep = st.place == q->goalPlaceIndex;
            // For the goal place, the cells bound the object's leading point; shift them to bound its origin.
            const Eigen::Vector3d shift =
                goalStep ? Eigen::Vector3d(-(q->region.into * q->region.leadBody.norm())) : Eigen::Vector3d::Zero();
            for (int c : fs.placeCells(st.place))
                sp.cells.push_back({fs.cells()[c].box.min() + shift, fs.cells()[c].box.max() + shift});
            region.places.push_back(sp);
            region.fallbackProbability = goalStep ? 0.02 : 0.05;
            if (options_.funnel)
                region.orientation = funnelSpec(*q);  // the region sampler uses its orientation part only
            const std::uint_fast32_t seed = static_cast<std::uint_fast32_t>(rng_.uniformInt(1, 1 << 30));
            ob::StateSamplerAllocator alloc;
            if (sp.cells.empty())
                alloc = [](const ob::StateSpace *s) { return s->allocDefaultStateSampler(); };
            else
                alloc = samplers::RegionSampler::allocator(region, seed);
            space->setStateSamplerAllocator([alloc, counter](const ob::StateSpace *s) -> ob::StateSamplerPtr {
                return std::make_shared<CountingSampler>(s, alloc(s), counter);
            });
            if (!goalStep && options_.keyConfigurations)
            {
                // The key configuration may be in plain sight of the current state: try the straight motion first.
                const ob::State *key = goal->as<ob::GoalState>()->getState();
                if (si_->checkMotion(current.get(), key))
                {
                    result->append(key);
                    space->copyState(current.get(), key);
                    properties_[label + " time REAL"] = std::to_string(seconds(t));
                    stepReports_.push_back(label + ": straight motion to the key configuration at border " +
                                           fs.borders()[st.border].name);
                    continue;
                }
            }
            if (goalStep && options_.keyConfigurations)
            {
                // From a key configuration the insertion is a straight motion along the hole's axis: try it first.
                const Eigen::Isometry3d from = stateToPose(current.get());
                ob::ScopedState<> end(space);
                bool direct = false;
                for (double f : {0.9, 0.7, 0.5})
                {
                    const double depth = q->region.minDepth + f * (q->region.maxDepth - q->region.minDepth);
                    poseToState(q->region.pose(depth, Eigen::Quaterniond(from.linear())), end.get());
                    if (goal->isSatisfied(end.get()) && si_->isValid(end.get()) && si_->checkMotion(current.get(), end.get()))
                    {
                        direct = true;
                        break;
                    }
                    if (ptc)
                        break;
                }
                if (direct)
                {
                    result->append(end.get());
                    properties_[label + " time REAL"] = std::to_string(seconds(t));
                    stepReports_.push_back(label + ": straight insertion into " + q->goalPlace + " from the key configuration");
                    continue;
                }
            }
            auto sub = std::make_shared<ob::ProblemDefinition>(si_);
            sub->addStartState(current.get());
            sub->setGoal(goal);
            ob::PlannerPtr inner = makeInner();
            prepareForOmpl152(*inner, sub);
            inner->setProblemDefinition(sub);
            inner->setup();
            const ob::PlannerStatus status = inner->solve(ptc);
            properties_[label + " time REAL"] = std::to_string(seconds(t));
            const std::string where = st.border >= 0 ? "border " + fs.borders()[st.border].name : "the goal region in " + q->goalPlace;
            if (status != ob::PlannerStatus::EXACT_SOLUTION)
            {
                properties_["failed step INTEGER"] = std::to_string(i + 1);
                stepReports_.push_back(label + ": crossing " + scene.places[st.place].name + " to " + where + ": " +
                                       status.asString());
                return ptc ? ob::PlannerStatus(ob::PlannerStatus::TIMEOUT) : status;
            }
            auto stepPath = std::static_pointer_cast<og::PathGeometric>(sub->getSolutionPath());
            for (std::size_t k = 1; k < stepPath->getStateCount(); ++k)
                result->append(stepPath->getState(k));
            space->copyState(current.get(), stepPath->getStates().back());
            stepReports_.push_back(label + ": crossed " + scene.places[st.place].name + " to " + where + " (" +
                                   std::to_string(stepPath->getStateCount()) + " states)");
        }
        properties_["key configurations found INTEGER"] = std::to_string(keysFound);
        pdef_->addSolutionPath(result, false, 0.0, getName());
        return ob::PlannerStatus::EXACT_SOLUTION;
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
