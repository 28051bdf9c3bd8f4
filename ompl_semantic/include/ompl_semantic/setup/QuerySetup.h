#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>

#include "ompl_semantic/environment/Environment.h"
#include "ompl_semantic/query/Experiment.h"
#include "ompl_semantic/query/PathPlanningQuery.h"

namespace ompl_semantic
{
    /** \brief A SimpleSetup whose problem definition is a PathPlanningQuery, so that every OMPL tool that takes a
        SimpleSetup (ompl::tools::Benchmark above all) runs the strategies and stock planners on a semantic query.

        OMPL 1.5.2's SimpleSetup has no setter for its problem definition, and it makes its path simplifier only
        in setGoal(), setGoalState() and setStartAndGoalStates(); a setup whose problem definition is put in place
        otherwise has none, and Benchmark (whose default Request simplifies every solution) dereferenced the
        missing simplifier on the first solved run. This class makes the simplifier for the query's goal when it
        is built, and makes it again in setup() whenever the problem definition's goal is no longer the one the
        simplifier was made for. OMPL 1.5.2's simplifier checks the motions it makes with the path's own space
        information, the planner's: a simplified path carries the planner's guarantee (translations exact, each
        rotating motion checked so that no point moves more than the motion resolution between two checks), not
        the finer one of the re-validation that `plan` and `bench` apply to their (unsimplified) paths. A user who
        needs the finer one re-validates after simplifying, with revalidatePath().

        Lifetime: the setup owns (shares) its space information, its query and, when it has one, the
        environment; the planners allocateStrategy() returns share the environment too. So a QuerySetup, or a
        planner taken from it, may outlive every other object the user created to build it. Not thread-safe. */
    class QuerySetup : public ompl::geometric::SimpleSetup
    {
    public:
        /** \brief \a env may be null; then allocateStrategy() and the default planner need a caller-set planner.
            \throws std::invalid_argument if \a query is null or was made for another space information. */
        QuerySetup(const ompl::base::SpaceInformationPtr &si, PathPlanningQueryPtr query,
                   std::shared_ptr<const Environment> env = nullptr);
        /** \brief As above, remembering the experiment the query was made from and the seed of its goal. */
        QuerySetup(const ompl::base::SpaceInformationPtr &si, PathPlanningQueryPtr query,
                   std::shared_ptr<const Environment> env, Experiment experiment, std::uint32_t seed);

        const PathPlanningQueryPtr &getQuery() const { return query_; }
        /** \brief The environment the query was built in; null if the setup was given none. */
        const std::shared_ptr<const Environment> &getEnvironment() const { return env_; }
        /** \brief The experiment the setup was made from (makeQuerySetup); nullopt otherwise. */
        const std::optional<Experiment> &getExperiment() const { return experiment_; }
        /** \brief The seed the query's goal was built with (makeQuerySetup), 0 if not known. */
        std::uint32_t getSeed() const { return seed_; }

        /** \brief One of the strategies G, GT, GTS, GO, GTO on this setup's space and environment, with the
            experiment's inner planner when the setup was made from one. \throws std::invalid_argument for an
            unknown strategy, std::logic_error if the setup has no environment. */
        ompl::base::PlannerPtr allocateStrategy(const std::string &strategy) const;

        /** \brief As SimpleSetup::setup(); when no planner (or planner allocator) was given and the setup has an
            environment, the planner is the experiment's strategy (GTO if the setup was not made from a file)
            instead of OMPL's default. Makes the path simplifier again if the goal changed. */
        void setup() override;

        /** \brief SimpleSetup's description, then the query's: action, goal place, constraints, topological path. */
        void print(std::ostream &out = std::cout) const override;

    private:
        void makeSimplifier();

        PathPlanningQueryPtr query_;
        std::shared_ptr<const Environment> env_;
        std::optional<Experiment> experiment_;
        std::uint32_t seed_ = 0;
        ompl::base::GoalPtr simplifierGoal_;  ///< the goal psk_ was made for
    };
    using QuerySetupPtr = std::shared_ptr<QuerySetup>;

    /** \brief From an experiment file to a setup ready to solve or benchmark, in one call: loads the experiment,
        its scene (Environment::load), evaluates the shipped knowledge with the scene's and the actions' facts
        (buildKnowledge), makes the object's space information (makeSpaceInformation) and constructs the query of
        action \a action (0-based, in file order). The knowledge base is not needed once the query exists and is
        not kept. \a seed seeds the goal's sampler; nullopt: the experiment's `planning: seed`. For reproducible
        runs, call ompl::RNG::setSeed(seed) before this (before any OMPL object exists).
        \throws InputError with file:line:col for any problem of the experiment, the scene, its meshes or the
        knowledge, and when \a action is out of range (located at the file). */
    QuerySetupPtr makeQuerySetup(const std::string &experimentFile, std::size_t action = 0,
                                 std::optional<std::uint32_t> seed = std::nullopt);

    /** \brief As above, for the action whose id is \a actionId. \throws InputError if no action has that id. */
    QuerySetupPtr makeQuerySetup(const std::string &experimentFile, const std::string &actionId,
                                 std::optional<std::uint32_t> seed = std::nullopt);
}  // namespace ompl_semantic
