#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include <ompl/base/Goal.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include "ompl_semantic/corridor/CellCorridor.h"
#include "ompl_semantic/environment/Scene.h"
#include "ompl_semantic/query/PathPlanningQuery.h"

namespace ompl_semantic
{
    /** \brief The motions GTO makes without its inner planner (README, "GTO along its topological path"): the body
        turned to a key configuration's orientation on the spot or at a free cell nearby, the crossing of a through
        hole along its axis, the straight insertion from the last key configuration, and the corridor through the
        free cells of a place. Every state and motion is checked by the space information (its validity checker and
        motion validator); nothing here keeps state between calls. */
    class KeyMotions
    {
    public:
        /** \brief How many of a place's free cells, nearest first, turnAtAFreeCell() tries to turn at when the body
            cannot turn where it is. Each costs up to two state checks and two motion checks (the turn by conservative
            advancement), so the bound caps the cost of a search that finds none. The octree is finest next to the
            body (cells of about 3 mm where it lies on a surface), so 64 cells reach 1 to 3 cm from it: enough for a
            lift off what it lies on (measured, the first cell that works: the 17th on shelf_underside, about the 30th
            on the low slot of test_corridor), not for leaving a slot first (the 913th for a peg that must stand up
            under a ceiling); such a step is the corridor's or the inner planner's. */
        static constexpr std::size_t turnCells = 64;

        enum class Turn
        {
            None,         ///< nowhere near: the body turns on the way
            OnTheSpot,    ///< \a turned is the current position in the new orientation
            AtAFreeCell,  ///< \a moved is a free cell's centre in the current orientation, \a turned the same there turned
            Stopped       ///< the termination condition fired
        };

        KeyMotions(ompl::base::SpaceInformationPtr si, const FreeSpace &freeSpace)
          : si_(std::move(si)), freeSpace_(freeSpace)
        {
        }

        /** \brief The body at \a current turned on the spot to \a orientation, into \a turned; false when that state
            or the rotation there is in collision. */
        bool turnOnTheSpot(const ompl::base::State *current, const Eigen::Quaterniond &orientation,
                           ompl::base::State *turned) const;
        /** \brief Where the body cannot turn on the spot (a peg lying on a shelf or a table): the first of
            the turnCells free cells of \a graph's place nearest it (corridor::nearestCells) whose centre it reaches by
            a translation, \a moved, and turns at, \a turned; every state and motion is checked. */
        Turn turnAtAFreeCell(const ompl::base::PlannerTerminationCondition &ptc, const corridor::PlaceCellGraph &graph,
                             const ompl::base::State *current, const Eigen::Quaterniond &orientation,
                             ompl::base::State *moved, ompl::base::State *turned) const;

        /** \brief Crossing a through hole entered aligned at \a entry: the configuration, in \a rotation, with the
            whole object (\a objectLength) just past the far opening; false when each of the three margins tried
            (from the passage's clearance) is in collision. */
        bool pastFarOpening(const InsertionRegion &entry, const PassageSpec &passage, double objectLength,
                            const Eigen::Quaterniond &rotation, ompl::base::State *exit) const;

        /** \brief The key configuration of an extract: \a current (the object in its hole, aligned) translated along
            the region's axis (out of the hole) until its leading point is \a margin short of the opening, into
            \a key; false when that state is in collision (the object is not aligned with the hole). One check. */
        bool withdrawalKey(const ompl::base::State *current, const InsertionRegion &region, double margin,
                           ompl::base::State *key) const;

        /** \brief The final insertion from \a current (a key configuration): a straight motion along the hole's axis
            to 90, 70 or 50 % of the region's depth, keeping the orientation, into a state that satisfies \a goal; only
            the deepest is tried once the condition has fired. */
        bool straightInsertion(const ompl::base::PlannerTerminationCondition &ptc, const ompl::base::State *current,
                               const InsertionRegion &region, const ompl::base::Goal &goal, ompl::base::State *end) const;

        /** \brief The positions of a corridor from \a start to \a key through the free cells of \a graph's place, the
            body turned to \a key's orientation (corridor::findCorridor; the first segment moves from \a start itself,
            so it may turn on the way); empty when there is none. \a stats says what the search did. */
        std::vector<Eigen::Vector3d> corridor(const ompl::base::PlannerTerminationCondition &ptc,
                                              const corridor::PlaceCellGraph &graph, const RigidBody &object,
                                              const ompl::base::State *start, const ompl::base::State *key,
                                              corridor::CorridorStats &stats) const;

        /** \brief \a state at \a position in \a orientation. */
        static void at(const Eigen::Vector3d &position, const Eigen::Quaterniond &orientation, ompl::base::State *state);

    private:
        ompl::base::SpaceInformationPtr si_;
        const FreeSpace &freeSpace_;
    };
}  // namespace ompl_semantic
