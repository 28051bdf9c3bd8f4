#pragma once

#include "ompl_semantic/environment/OntoFit.h"
#include "ompl_semantic/query/GoalRegions.h"

namespace ompl_semantic
{
    /** \brief The mount action (docs/onto.md): a moving part with a bore goes onto a fixed shaft. The facts the rules
        of knowledge/mount.yaml need, the goal region and the probe of how far the part slides down the shaft. */

    /** \brief shaft_of(?place, ?body) of every shaft place of the scene. */
    void emitShaftPlaceFacts(const Environment &env, datalog::KnowledgeBase &kb);

    /** \brief Facts of mount action \a a: bore_of(?o, ?h) of each hole of its object; for each shaft place of the
        reference (the shaft body, or the place itself) and each bore, bore_fit(?a, ?h, ?p, ?clearance) and
        bore_roll(?a, ?h, ?p, ?n) (0: roll free); shaft_travel(?a, ?p, ?metres) of the best-fitting bore. */
    void emitMountFacts(const Environment &env, const ActionSpec &a, datalog::KnowledgeBase &kb);

    /** \brief The region of \a fit's bore on shaft place \a shaft, without its depths: the bore's leading opening on
        the shaft's axis below the tip, the bore's axis along the shaft's (+z of a through bore toward the tip, a
        blind one turned over), the roll free for a round pair, one of n for an n-fold pair. */
    InsertionRegion ontoRegion(const RigidBody &part, const BoreFit &fit, const Place &shaft);

    /** \brief How far below the shaft's tip the leading point of \a region goes before the part touches anything
        (the base, a shoulder, a part already on the shaft), found by sliding it down in 0.5 mm steps and bisecting
        the first contact to 10 um; 0 when the part touches something with its bore at the tip already.
        At most \a limit. */
    double seatTravel(const Environment &env, const RigidBody &part, const InsertionRegion &region, double limit);

    /** \brief The goal of mount \a a onto shaft place \a shaft (one of the rules' goal places): the part seated 0.1
        to 0.2 mm before contact, with the bore the rules chose (mount_bore).
        \throws InputError at the action when the rules chose no bore or the shaft leaves no travel. */
    ActionGoal mountGoal(const Environment &env, const datalog::KnowledgeBase &kb, const ActionSpec &a,
                         const Place &shaft);
}  // namespace ompl_semantic
