#pragma once

#include <memory>
#include <string>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "ompl_semantic/environment/Environment.h"
#include "ompl_semantic/ontology_rules/KnowledgeBase.h"
#include "ompl_semantic/query/Experiment.h"
#include "ompl_semantic/query/PathPlanningQuery.h"

namespace ompl_semantic
{
    /** \brief Adds the environment's facts (bodies, classes, attributes, geometric elements in world
        coordinates, places, borders, adjacency, clearances) to a knowledge base; vocabulary in
        ontology_rules/README.md. */
    void emitSceneFacts(const Environment &env, datalog::KnowledgeBase &kb);
    /** \brief Adds the facts of a primitive action specification. */
    void emitActionFacts(const ActionSpec &action, datalog::KnowledgeBase &kb);
    /** \brief Adds topological_cost(action, hole, metres) for every hole of the action's reference (or the reference
        place itself): the length of the minimum-cost path of the topological graph (unit place costs) from the
        object's start pose through the borders' centres to the hole's opening centre. Holes the graph does not
        connect get no fact. Computed here, not in the rules: the Datalog engine knows nothing of the graph. */
    void emitTopologicalCosts(const Environment &env, const ActionSpec &action, datalog::KnowledgeBase &kb);

    /** \brief Refuses a user's knowledge file (or one it imports) with a rule whose id is a shipped rule's: the
        engine would keep both, not replace the shipped one. \throws InputError located at the user's id. */
    void checkUserRuleIds(const std::vector<std::string> &files);

    /** \brief Loads the shipped knowledge plus \a extraFiles, the scene's and the actions' facts, and
        evaluates. \throws InputError carrying every error diagnostic (file:line:col). */
    datalog::KnowledgeBase buildKnowledge(const Environment &env, const std::vector<ActionSpec> &actions,
                                          const std::vector<std::string> &extraFiles = {});

    /** \brief The SE(3) space of a free-flying body in the scene's workspace, with the FCL validity checker,
        the longest valid segment set from the scene's clearance, and a SweptMotionValidator (translations in one
        exact swept test, other motions by conservative advancement) whose finest step is \a resolution (metres of
        motion of any point; 0: the environment's motion resolution). */
    ompl::base::SpaceInformationPtr makeSpaceInformation(const Environment &env, const std::string &body,
                                                         double resolution = 0.0);

    /** \brief The Path Planning Query Constructor (PPQC, paper 3.4): turns a primitive action into a
        PathPlanningQuery from the Datalog results (goal place, Against / SameDirection constraints), the
        environment (start pose, goal region in the hole, topological path). */
    class QueryConstructor
    {
    public:
        QueryConstructor(const Environment &env, const datalog::KnowledgeBase &kb) : env_(env), kb_(kb) {}
        /** \throws InputError (located at the action) when the action cannot become a query: no goal place
            (e.g. the object fits no hole), missing geometric elements, a start in collision. */
        PathPlanningQueryPtr construct(const ActionSpec &action, const ompl::base::SpaceInformationPtr &si,
                                       std::uint_fast32_t seed) const;

    private:
        /** The action's object; \throws InputError unless it is a movable body and the reference a body or place. */
        const RigidBody &movableObject(const ActionSpec &action) const;
        /** The rules' goal places; \throws InputError for none (saying which holes were tried) and for several when
            the action says several_goals: refuse. */
        std::vector<std::string> goalPlaces(const ActionSpec &action, const RigidBody &body) const;
        /** The goal places as candidates in rank order (goal_rank's cost, smallest first; ties and unranked places
            by name, unranked last), with their place and rank cost only. */
        std::vector<GoalCandidate> rankedCandidates(const ActionSpec &action, const RigidBody &body) const;
        /** The rest of a candidate: its place index, proof, constraints (goal_constraint), clearance and goal region.
            \throws InputError when the place is no hole or a constrained element is not in the scene. */
        void completeCandidate(const ActionSpec &action, const RigidBody &body, GoalCandidate &c) const;
        /** The through holes, other than the goal places, where the rules say the object must pass aligned
            (passage_constraint). */
        std::vector<PassageSpec> passages(const ActionSpec &action, const RigidBody &body,
                                          const std::vector<GoalCandidate> &candidates) const;
        /** The places' complexity and congestion, which GTS and GTO's graph costs read. */
        void placeSemantics(PathPlanningQuery &q) const;
        /** The start's place and each candidate's topological path (unit place costs). */
        void topologicalPaths(PathPlanningQuery &q) const;

        const Environment &env_;
        const datalog::KnowledgeBase &kb_;
    };
}  // namespace ompl_semantic
