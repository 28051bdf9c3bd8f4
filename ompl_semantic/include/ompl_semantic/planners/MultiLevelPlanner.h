#pragma once

#include <functional>
#include <map>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_semantic/environment/Environment.h"
#include "ompl_semantic/query/PathPlanningQuery.h"
#include "ompl_semantic/samplers/FunnelSpec.h"

namespace ompl_semantic
{
    namespace corridor
    {
        class PlaceCellGraph;
    }

    /** \brief What a strategy uses of the multi-level model (paper 2.4.2 and 3.6). */
    struct StrategyOptions
    {
        bool topological = false;        ///< coarse plan in the topological graph, one inner query per step
        bool semanticCosts = false;      ///< graph costs depend on the places' complexity and congestion
        bool funnel = false;             ///< orientation funnel + approach-axis bias while sampling
        bool keyConfigurations = false;  ///< step goals are key configurations at the borders
    };

    /** \brief The multi-level planners G, GT, GTS, GO and GTO as one OMPL planner parameterised by what it uses.
        The problem definition must be a PathPlanningQuery for every strategy but G (which runs its inner
        planner on any problem). Every knob is a declared parameter, so ompl::tools::Benchmark logs it.
        Per run it records, as planner-data properties: samples drawn, collision checks, topological steps,
        the time of each step, whether each border's key configuration was found, and the failed step.
        The state space's sampler allocator is replaced during solve() and cleared afterwards. */
    class MultiLevelPlanner : public ompl::base::Planner
    {
    public:
        MultiLevelPlanner(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const Environment> env,
                          const std::string &name, StrategyOptions options);
        ~MultiLevelPlanner() override;

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        const StrategyOptions &options() const { return options_; }
        /** \brief What the last solve() recorded (the planner-data properties). */
        const std::map<std::string, std::string> &runProperties() const { return properties_; }
        /** \brief The goal place the last solved path ends in (one of the query's candidates), empty if unsolved. */
        const std::string &usedGoalPlace() const { return usedGoalPlace_; }
        /** \brief Human-readable outcome of each step of the last solve(). */
        const std::vector<std::string> &stepReports() const { return stepReports_; }

        void setInnerPlanner(const std::string &name);
        /** \brief A time limit of its own, checked at every evaluation of the termination condition; 0 = none.
            ompl::tools::Benchmark evaluates its condition only every 0.1 s, so a campaign sets this to the run's
            limit to keep the overshoot to one planner iteration. */
        void setTimeLimit(double seconds) { timeLimit_ = seconds; }
        const std::string &getInnerPlanner() const { return inner_; }
        void setRange(double r) { range_ = r; }
        double getRange() const { return range_; }
        void setGoalBias(double g) { goalBias_ = g; }
        double getGoalBias() const { return goalBias_; }
        void setFunnelRadius(double r) { funnelRadius_ = r; }
        double getFunnelRadius() const { return funnelRadius_; }
        void setFunnelAngleAtRadius(double a) { angleAtRadius_ = a; }
        double getFunnelAngleAtRadius() const { return angleAtRadius_; }
        void setFunnelAngleAtGoal(double a) { angleAtGoal_ = a; }
        double getFunnelAngleAtGoal() const { return angleAtGoal_; }
        void setAxisProbability(double p) { axisProbability_ = p; }
        double getAxisProbability() const { return axisProbability_; }
        /** \brief Radial spread of approach-axis samples per metre along the axis (std = slope * distance). */
        void setAxisSlope(double s) { axisSlope_ = s; }
        double getAxisSlope() const { return axisSlope_; }
        void setUniformProbability(double p) { uniformProbability_ = p; }
        double getUniformProbability() const { return uniformProbability_; }
        /** \brief linear, quadratic or exponential (the funnel's half-angle between the radius and the goal). */
        void setFunnelProfile(const std::string &p);
        const std::string &getFunnelProfile() const { return profile_; }
        void setNarrowCost(double c) { narrowCost_ = c; }
        double getNarrowCost() const { return narrowCost_; }
        /** \brief GTO: when a key configuration is out of sight, follow the free cells of the place to it before
            running the inner planner (default true; false: the inner planner takes every such step, as in the
            paper). */
        void setCorridor(bool on) { corridor_ = on; }
        bool getCorridor() const { return corridor_; }
        void setKeyAttempts(unsigned n) { keyAttempts_ = n; }
        unsigned getKeyAttempts() const { return keyAttempts_; }
        /** \brief Seconds the topological strategies give each goal place but the last before falling back to the next
            in rank order; 0: an equal share of what remains of setTimeLimit(), or 1 s without one. */
        void setCandidateTime(double s) { candidateTime_ = s; }
        double getCandidateTime() const { return candidateTime_; }

    private:
        double timeLimit_ = 0.0;
        struct Step
        {
            int place = -1;   ///< the place crossed
            int border = -1;  ///< the border reached; -1 for the last step (goal region)
        };
        ompl::base::PlannerStatus solveDirect(const ompl::base::PlannerTerminationCondition &ptc);
        /** The inner planner on \a problem, sampling from the funnel \a spec if given, else uniformly. */
        ompl::base::PlannerStatus solveDirectTo(const ompl::base::PlannerTerminationCondition &ptc,
                                                const ompl::base::ProblemDefinitionPtr &problem,
                                                const std::optional<samplers::FunnelSpec> &spec);
        /** One attempt at one goal place: its condition (the candidate's share of the time), the place, its goal. */
        using Attempt = std::function<ompl::base::PlannerStatus(const ompl::base::PlannerTerminationCondition &,
                                                                const GoalCandidate &, const ompl::base::GoalPtr &)>;
        /** The query's goal places in rank order, each with its share of the time, until one attempt solves. */
        ompl::base::PlannerStatus tryCandidates(const ompl::base::PlannerTerminationCondition &ptc,
                                                const PathPlanningQuery &q, const Attempt &attempt);
        /** Seconds for the \a k-th of \a n candidates, \a elapsed s after the first began: candidate_time, else an
            equal share of what remains of setTimeLimit(), else 1 s; 0 for the last, which has whatever remains. */
        double candidateShare(std::size_t k, std::size_t n, double elapsed) const;
        /** Tries the query's goal places in rank order, each with its share of the time (solveTo). */
        ompl::base::PlannerStatus solveSteps(const ompl::base::PlannerTerminationCondition &ptc);
        /** The coarse plan to \a target and one step along it after the other; \a targetGoal is the goal of the last. */
        ompl::base::PlannerStatus solveTo(const ompl::base::PlannerTerminationCondition &ptc, const PathPlanningQuery &q,
                                          const GoalCandidate &target, const ompl::base::GoalPtr &targetGoal);
        /** The coarse plan: the minimum-cost path of the topological graph from the start to \a target (costs from
            placeCost), as steps, the last one into the goal region; empty, and said so, when the graph does not
            connect them. */
        std::vector<Step> coarsePlan(const PathPlanningQuery &q, const GoalCandidate &target);
        struct CandidateRun;
        /** Step \a i of the coarse plan: its goal (crossingGoal, borderKey, or the goal region), then GTO's straight
            motions to it (keyStep, the straight insertion), else the inner planner (innerStep). Records the step's
            time and what it did; the status of a failed step (TIMEOUT once the condition has fired). */
        ompl::base::PlannerStatus step(const ompl::base::PlannerTerminationCondition &ptc, CandidateRun &run,
                                       std::size_t i, const Step &st);
        enum class StepGoal
        {
            Reached,  ///< the step is made already (a straight crossing)
            Found,    ///< the step's goal is \a key
            Failed    ///< none: \a words say why
        };
        /** Crossing the through hole entered aligned at the last border: the configuration past its far opening, and
            the straight motion along its axis there when that is free. */
        StepGoal crossingGoal(CandidateRun &run, const Step &st, ompl::base::State *key, std::string &words);
        /** The key configuration at the step's border: aligned at the opening of the goal hole or of a through hole the
            rules constrain (GTO), else of random orientation; records its tries. */
        StepGoal borderKey(const ompl::base::PlannerTerminationCondition &ptc, CandidateRun &run, std::size_t i,
                           const Step &st, ompl::base::State *key, std::string &words);
        /** Issue 22, tried when GTO's straight motions do not reach \a key, the step's key configuration at the opening
            of the goal hole or of a through hole entered aligned: the chain of coaxial bores before that opening
            (BoreChain::reachThrough, keyStep to the chain's own key), \a entered and \a enteredPlace from chainEntry.
            False when it fails; \a tried then says what failed (ChainSteps.cpp). */
        bool chainStep(const ompl::base::PlannerTerminationCondition &ptc, CandidateRun &run, const Step &st,
                       const InsertionRegion &entered, int enteredPlace, const ompl::base::State *key,
                       std::string &words, std::string &tried);
        /** The region of the hole (\a place) whose opening the key of step \a st is aligned at, when a chain of coaxial
            through bores lies before that opening (BoreChain::before); else null. */
        const InsertionRegion *chainEntry(const CandidateRun &run, const Step &st, int &place) const;
        /** The inner planner from the run's current state to \a goal, sampling in the place crossed (placeSampler);
            \a words say what it did or why it failed. */
        ompl::base::PlannerStatus innerStep(const ompl::base::PlannerTerminationCondition &ptc, CandidateRun &run,
                                            const Step &st, const ompl::base::GoalPtr &goal, std::uint_fast32_t seed,
                                            std::string &words);
        /** The region sampler of the place crossed (with the funnel's orientations for GO and GTO), counting samples. */
        ompl::base::StateSamplerAllocator placeSampler(const CandidateRun &run, const Step &st,
                                                       std::uint_fast32_t seed) const;
        ompl::base::PlannerPtr makeInner() const;
        /** A collision-free configuration aligned with \a entry's orientation, its leading point just outside the
            opening (a margin from the clearance); tries while the condition allows (key_attempts, 0 = no bound).
            Every other try takes the allowed orientation nearest \a reference's (the body's where the step starts):
            the less it turns, the cheaper and likelier the motion there. */
        bool alignedKey(const InsertionRegion &entry, double clearance, const ompl::base::PlannerTerminationCondition &ptc,
                        const ompl::base::State *reference, ompl::base::State *key, std::uint64_t &tries);
        /** A collision-free configuration of random orientation with its origin on \a border (no orientation
            knowledge: GT, GTS and every border that is no hole's opening). */
        bool randomKey(const Border &border, const ompl::base::PlannerTerminationCondition &ptc, ompl::base::State *key,
                       std::uint64_t &tries);
        /** The face adjacency of \a place's free cells, built on its first use and kept. */
        const corridor::PlaceCellGraph &cellGraph(int place);
        /** GTO's motions to the key configuration \a key from \a current, both in \a place, in this order: turned on
            the spot (or at the nearest free cell where it can turn) then straight; straight; with the funnel, the
            body turned to the key's orientation along the centres of the place's free cells (KeyMotions::corridor).
            Every motion is checked by the space's validator. Appends the states to \a path, moves \a current to
            \a key and says how in \a report; false, with nothing appended, when none works (the inner planner then
            takes the step). \a full false: when the body turns first, only the straight motion after the turn (the
            turning motion straight to \a key, checked by conservative advancement, and the corridor are left out:
            a chain of bores is tried before them, issue 22). */
        bool keyStep(const ompl::base::PlannerTerminationCondition &ptc, const RigidBody &object, int place,
                     ompl::base::State *current, const ompl::base::State *key, ompl::geometric::PathGeometric &path,
                     std::string &report, bool full = true);
        /** Adds \a value to the INTEGER property \a name (0 when absent). */
        void addToProperty(const std::string &name, std::size_t value);
        /** The funnel (orientation schedule and approach-axis bias) towards the query's goal region. */
        samplers::FunnelSpec funnelSpec(const PathPlanningQuery &q) const;
        samplers::FunnelSpec funnelSpec(const PathPlanningQuery &q, const GoalCandidate &goal) const;
        double placeCost(int place) const;

        std::shared_ptr<const Environment> env_;
        StrategyOptions options_;
        std::string inner_ = "RRTConnect";  ///< a step's goal is one key configuration: two trees (issue 12's sweep); RRT is the paper's
        double range_ = 0.0;
        double goalBias_ = 0.05;
        double funnelRadius_ = 0.0;  ///< 0: four times the body's radius (funnelSpecFor)
        double angleAtRadius_ = 1.5707963267948966;
        double angleAtGoal_ = 0.0;   ///< 0: derived from the clearance
        double axisProbability_ = 0.6;
        double uniformProbability_ = 0.05;
        double axisSlope_ = 0.02;
        double narrowCost_ = 10.0;
        std::string profile_ = "exponential";
        unsigned keyAttempts_ = 0;  ///< 0: no bound, the time limit decides
        bool corridor_ = true;
        double candidateTime_ = 0.0;
        std::string usedGoalPlace_;
        ompl::RNG rng_;
        std::map<std::string, std::string> properties_;
        std::vector<std::string> stepReports_;
        std::shared_ptr<std::uint64_t> samples_;
        std::map<int, std::shared_ptr<const corridor::PlaceCellGraph>> cellGraphs_;  ///< per place, built on demand
    };

    /** \brief Allocates one of the strategies by name: G, GT, GTS, GO, GTO. \throws std::invalid_argument. */
    ompl::base::PlannerPtr allocateStrategy(const std::string &strategy, const ompl::base::SpaceInformationPtr &si,
                                            std::shared_ptr<const Environment> env);
    StrategyOptions strategyOptions(const std::string &strategy);
}  // namespace ompl_semantic
