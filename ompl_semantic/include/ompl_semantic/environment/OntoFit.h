#pragma once

#include <vector>

#include "ompl_semantic/environment/Environment.h"

namespace ompl_semantic
{
    /** \brief How one bore of a moving part fits a fixed shaft (docs/onto.md). A through bore goes on floor first
        (the part keeps its hole frame's +z along the shaft's +z, toward the tip); a blind bore (a cap) goes on
        mouth first, turned over. */
    struct BoreFit
    {
        const HoleInfo *bore = nullptr;
        /** \brief Radial clearance of the shaft's section in the bore's at the best roll (metres; < 0: no fit). */
        double clearance = -1.0;
        double roll = 0.0;  ///< roll of the shaft's section in the bore's that achieves it
        /** \brief Rolls about the axis that map the pair onto itself: 0 when either section is round (roll free),
            else the shaft section's symmetry order. */
        int rollOrder = 1;
        bool throughBore() const { return bore && bore->cut.through; }
    };

    /** \brief The fit of \a bore of \a part on the shaft of shaft place \a shaft (whose body is \a shaftBody). */
    BoreFit boreFit(const HoleInfo &bore, const RigidBody &shaftBody);

    /** \brief The best-fitting bore of \a part on \a shaftBody (largest clearance); bore == nullptr if it has none. */
    BoreFit bestBoreFit(const RigidBody &part, const RigidBody &shaftBody);

    /** \brief The clearance of every movable part with holes on every shaft place (Place::onto) of \a scene, as the
        Environment keeps them: they take part in the motion resolution as an insertion's do. */
    std::vector<Clearance> ontoClearances(const Scene &scene);
}  // namespace ompl_semantic
