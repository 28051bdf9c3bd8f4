#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_semantic/environment/Scene.h"
#include "ompl_semantic/query/PathPlanningQuery.h"

namespace ompl_semantic
{
    /** \brief Bores on one line (issue 22): a peg through a guide plate into a blind hole below it, a pin through a
        bracket into a base. The object may be in several of them at once, so GTO's crossing of one hole at a time
        ("until the whole object is past the far opening") cannot make the step; the chain crossing moves the object
        along the common axis through every bore of the chain in one straight motion, aligned with all of them.
        Two uses, both tried only after GTO's own motions failed (so a scene they solve is unchanged):
        - reachThrough(): a step's key configuration at a hole's opening that the straight motions do not reach; the
          chain's key configuration is the same pose moved back along the axis, just outside the outermost coaxial
          through bore before the opening, and the step is: to that key (the caller's approach), then straight.
        - continueInto(): the crossing of a through hole that has no free configuration past its far opening (the next
          bore is nearer than the object is long); the object goes on straight into the next opening on the axis.
        Coaxial: the bore's axis parallel to the line within 0.1 degree and its mouths within a tenth of its section's
        circumradius (at most 1 mm) of the line. Every state and motion is checked by the space information; no
        random numbers are drawn (a seed gives the same path with or without a chain). Bores whose axes differ (offset
        bores) are no chain: the object must leave the first before it turns, which the step-by-step crossing does. */
    class BoreChain
    {
    public:
        /** \brief One hole on the line, at signed distances along the line's direction from its origin. */
        struct Bore
        {
            int place = -1;          ///< index into Scene::places (a hole place)
            double nearAt = 0.0;     ///< its mouth nearest the line's origin (a blind hole: its opening)
            double farAt = 0.0;      ///< its other mouth (a blind hole: its floor)
            bool through = false;
        };

        BoreChain(ompl::base::SpaceInformationPtr si, const Scene &scene) : si_(std::move(si)), scene_(scene) {}

        /** \brief The hole places coaxial with the line through \a origin along \a direction, other than \a except, in
            the order the line meets them (by their near mouth). Those before the origin have negative distances. */
        std::vector<Bore> along(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, int except) const;

        /** \brief The through bores a motion along \a entered's axis passes before it reaches \a entered's opening,
            outermost last (every one lies wholly before the opening); \a enteredPlace excluded. */
        std::vector<Bore> before(const InsertionRegion &entered, int enteredPlace) const;

        /** \brief \a to = \a from translated by \a distance along \a direction (the orientation kept). */
        static void translated(const ompl::base::State *from, const Eigen::Vector3d &direction, double distance,
                               ompl::base::State *to);

        /** \brief How the caller reaches the chain's key configuration (GTO's straight motions and corridor): appends
            to the path and moves the current state there, or returns false having appended nothing. */
        using Approach = std::function<bool(const ompl::base::State *chainKey, std::string &how)>;

        /** \brief The step to \a key (aligned at \a entered's opening, the leading point a margin outside it) through
            the chain before it: \a approach to the chain's key configuration, then one straight motion along the
            axis to \a key, appended to \a path; \a current moves to \a key. False, with nothing appended, when there
            is no chain, the chain's key is in collision, the straight motion is not free or \a approach fails;
            \a words say which. */
        bool reachThrough(const InsertionRegion &entered, int enteredPlace, const ompl::base::State *key,
                          const Approach &approach, ompl::geometric::PathGeometric &path, ompl::base::State *current,
                          std::string &words) const;

        /** \brief The crossing of the through hole \a crossed (\a length long, entered aligned at \a entered's
            opening, \a current the key there) continued into the next mouth on its axis beyond its far opening: one
            straight motion to where the leading point is as far outside that mouth as it is now outside the entered
            one. False, with nothing appended, when there is no such mouth or the motion is not free. */
        bool continueInto(const InsertionRegion &entered, int crossed, double length,
                          ompl::geometric::PathGeometric &path, ompl::base::State *current, std::string &words) const;

        /** \brief The names of \a bores' places joined by ", ". */
        std::string names(const std::vector<Bore> &bores) const;

    private:
        ompl::base::SpaceInformationPtr si_;
        const Scene &scene_;
    };
}  // namespace ompl_semantic
