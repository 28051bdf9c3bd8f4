#pragma once

#include "ompl_semantic/environment/Scene.h"
#include "ompl_semantic/query/Experiment.h"

namespace ompl_semantic
{
    /** \brief The depths (metres past the opening) between which the leading point of an insertion's goal lies. */
    struct DepthRange
    {
        double min = 0.0, max = 0.0;
    };

    /** \brief How far the peg's tip can go into \a hole before the part meets something, and what it meets: the
        hole's floor (a blind hole) or the part's shoulder against the socket's face (a peg on a wider part),
        whichever comes first (through a through hole only the shoulder stops it: a bolt's shank leaves by the far
        opening); a part without a shoulder in a through hole goes the shorter of its peg's length and the hole's
        depth. 0.1 mm (at most a twentieth of it) is kept short of the contact. */
    double seatedDepth(const PegInfo &peg, const Place &hole, std::string *stop = nullptr);

    /** \brief The goal depths of insert \a action (its `depth`, ActionSpec::depth) of \a peg into \a hole: seated,
        full or the depth given, each as a band 0.1 mm deep ending there; nullopt for the default range.
        \throws InputError at the action's `depth` when the depth given lies past what stops the part. */
    std::optional<DepthRange> actionDepths(const ActionSpec &action, const PegInfo &peg, const Place &hole);
}  // namespace ompl_semantic
