#include "ompl_semantic/setup/QuerySetup.h"

#include <stdexcept>

#include <ompl/geometric/PathSimplifier.h>

#include "ompl_semantic/planners/MultiLevelPlanner.h"
#include "ompl_semantic/query/ActionWords.h"
#include "ompl_semantic/query/QueryConstructor.h"

namespace ompl_semantic
{
    QuerySetup::QuerySetup(const ompl::base::SpaceInformationPtr &si, PathPlanningQueryPtr query,
                           std::shared_ptr<const Environment> env)
      : ompl::geometric::SimpleSetup(si), query_(std::move(query)), env_(std::move(env))
    {
        if (!query_)
            throw std::invalid_argument("QuerySetup: the query is null");
        if (query_->getSpaceInformation() != si)
            throw std::invalid_argument("QuerySetup: the query of action '" + query_->action.id +
                                        "' was made for another space information than the setup's");
        pdef_ = query_;
        makeSimplifier();
    }

    QuerySetup::QuerySetup(const ompl::base::SpaceInformationPtr &si, PathPlanningQueryPtr query,
                           std::shared_ptr<const Environment> env, Experiment experiment, std::uint32_t seed)
      : QuerySetup(si, std::move(query), std::move(env))
    {
        experiment_ = std::move(experiment);
        seed_ = seed;
    }

    void QuerySetup::makeSimplifier()
    {
        simplifierGoal_ = pdef_->getGoal();
        psk_ = std::make_shared<ompl::geometric::PathSimplifier>(si_, simplifierGoal_);
    }

    ompl::base::PlannerPtr QuerySetup::allocateStrategy(const std::string &strategy) const
    {
        if (!env_)
            throw std::logic_error("QuerySetup::allocateStrategy('" + strategy +
                                   "'): the setup was built without an environment");
        auto planner = std::make_shared<MultiLevelPlanner>(si_, env_, strategy, strategyOptions(strategy));
        if (experiment_)
            planner->setInnerPlanner(experiment_->planner);
        return planner;
    }

    void QuerySetup::setup()
    {
        if (!planner_ && !pa_ && env_)
            planner_ = allocateStrategy(experiment_ ? experiment_->strategy : "GTO");
        // A caller may have given the problem definition another goal without going through setGoal().
        if (!psk_ || pdef_->getGoal() != simplifierGoal_)
            makeSimplifier();
        ompl::geometric::SimpleSetup::setup();
    }

    void QuerySetup::print(std::ostream &out) const
    {
        ompl::geometric::SimpleSetup::print(out);
        const PathPlanningQuery &q = *query_;
        out << "Semantic query of action '" << q.action.id << "': " << describeAction(q.action.identity, q.object, q.action.reference)
            << "\n";
        out << "  goal place " << q.goalPlace << ", clearance " << q.clearance << " m\n";
        for (const auto &c : q.constraints)
            out << "  constraint " << c.relation << " on " << c.element << ": R * [" << c.bodyVector.transpose()
                << "] = [" << c.worldVector.transpose() << "]\n";
        out << "  topological path:";
        if (env_)
            for (int b : q.topologicalPath)
                out << " " << env_->freeSpace().borders()[b].name;
        else
            for (int b : q.topologicalPath)
                out << " border#" << b;
        out << "\n";
        if (experiment_)
            out << "  from " << experiment_->file << ", seed " << seed_ << "\n";
    }

    QuerySetupPtr makeQuerySetup(const std::string &experimentFile, std::size_t action,
                                 std::optional<std::uint32_t> seed)
    {
        Experiment exp = loadExperiment(experimentFile);
        if (action >= exp.actions.size())
            throw InputError({exp.file}, "action index " + std::to_string(action) + " (0-based): the experiment has " +
                                             std::to_string(exp.actions.size()) + " action(s)");
        const std::uint32_t s = seed ? *seed : exp.seed;
        std::shared_ptr<const Environment> env = Environment::load(exp.scenePath);
        const datalog::KnowledgeBase kb = buildKnowledge(*env, exp.actions, exp.knowledge);
        const ActionSpec &spec = exp.actions[action];
        ompl::base::SpaceInformationPtr si = makeSpaceInformation(*env, spec.object);
        PathPlanningQueryPtr query = QueryConstructor(*env, kb).construct(spec, si, s);
        return std::make_shared<QuerySetup>(si, std::move(query), std::move(env), std::move(exp), s);
    }

    QuerySetupPtr makeQuerySetup(const std::string &experimentFile, const std::string &actionId,
                                 std::optional<std::uint32_t> seed)
    {
        const Experiment exp = loadExperiment(experimentFile);
        std::string known;
        for (std::size_t i = 0; i < exp.actions.size(); ++i)
        {
            if (exp.actions[i].id == actionId)
                return makeQuerySetup(experimentFile, i, seed);
            known += (known.empty() ? "" : ", ") + exp.actions[i].id;
        }
        throw InputError({exp.file}, "no action with id '" + actionId + "' (the experiment has: " + known + ")");
    }
}  // namespace ompl_semantic
