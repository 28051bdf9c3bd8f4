#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ompl_semantic/environment/Mesh.h"
#include "ompl_semantic/environment/Section2D.h"
#include "ompl_semantic/features/Features.h"
#include "ompl_semantic/features/SectionFit.h"

namespace ompl_semantic
{
    namespace features
    {
        /** \brief A peg as a scene declares it, in the mesh (body) frame. */
        struct DeclaredPeg
        {
            std::string name;
            /** \brief Origin at the centre of the tip face; z = -direction (out of a hole once the peg is in it: the
                frame of the hole it enters), x and y as frameFromAxis(-direction, tip) gives them. */
            Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
            Section2D section;   ///< in the frame's xy plane, centred on the origin (rotation already applied)
            double length = 0.0; ///< from the tip face back along +z of the frame (into the part)
        };

        /** \brief What the mesh says of a declared peg. */
        struct PegCheck
        {
            bool shoulder = false; ///< material wider than the section just behind the peg's base
        };

        /** \brief Checks a declared peg against the mesh.
            - Beyond the tip face (the frame's z = -eps) no material covers the section: there may be material beside
              it (a shroud) and a lead-in within the section (a chamfer, a rounded or conical tip), but the section
              measured just inside the tip must not go on over the next vertex level interval beyond it (then the
              message says how much further out the tip is).
            - From the tip to \a length every slice (z = +d, d in (0, length), near both ends of every vertex level
              interval and at its middle, at most 96 intervals) has material at the centre (at an interior point of
              the section when its centre lies outside it, as a U's), and the material loop around it is the
              declared section within the tolerance (plus the facets of a declared circle and of a tessellated circle
              in the mesh, as verifyHole allows): not wider, not narrower, with no other boundary inside the section.
            - Behind the base: the section measured just inside the base going on over the next level interval is an
              error saying how long the peg really is; material reaching beyond the section measured at the tip (by
              four length tolerances), just behind the base or in the middle of the next level interval, is a
              shoulder; nothing, or a tail within the section (a chamfer at the far end of a bare prism), is none.
            Sections are compared with each other as detectPegs compares them, so a detected peg verifies as
            declared. A fine fillet at the base whose first facets widen the section by less than the tolerance
            counts as part of the peg (its length then includes them).
            \throws FeatureError with a message in mm saying where it contradicts the mesh, e.g. "peg 'spigot': at
            4.000 mm behind the tip the material reaches 2.500 mm beyond the declared section". */
        PegCheck verifyPeg(const TriangleMesh &mesh, const DeclaredPeg &peg, const FeatureTolerances &tol = {});

        /** \brief A peg found in a mesh (PegFeature is the whole-body prism of inferPeg). */
        struct DetectedPeg
        {
            std::string name;        ///< peg1, peg2, ... in order of tip centres by x, then y, then z
            Eigen::Isometry3d frame; ///< as DeclaredPeg::frame
            SectionFit section;      ///< centred, in the frame's xy
            double length = 0.0;     ///< of the constant section, from the tip face to the base
            bool shoulder = false;
            /** \brief The pointing direction (out of the tip face): -z of the frame. */
            Eigen::Vector3d direction() const { return -frame.linear().col(2); }
            /** \brief One line for `check`: "peg1: axis (0, 1, 0) tip at (0, 60, 0) mm, circle d=20.0000 mm (64
                facets), length 20.000 mm, on a shoulder" ("no shoulder" for a bare prism). */
            std::string describe() const;
            /** \brief As a declaration, for verifyPeg and the environment model. */
            DeclaredPeg declared() const;
        };

        /** \brief The prismatic protrusions of a mesh. Along each candidate axis, from each end of the slice stack
            inward, every solid material loop (no cavity inside) that is constant over consecutive intervals and
            whose tip side is free (nothing beyond it over the loop but a lead-in within it: a chamfer, a cone) is a
            peg when, just behind its base,
            - a wider loop surrounds it (a shoulder: the face of the part it stands on; a peg flush with a side of
              its part has none, and is not detected), or
            - the body ends, or narrows within it by a taper only: the whole body is the prism (a bare prism). Whole
              bodies count along the axis of the longest run only (a cube: along each of its three), at the -axis
              end, and at the +axis end too when the two ends differ (a pen: its flat end and its conical one).
            Several loops at one end are several pegs (a two-pin plug); pegs of different lengths are found too. A
            mesh whose axis has more than 96 vertex levels is cut into 96 equal intervals (sliceAlong), so the tip
            and base are then placed to one interval.
            \throws FeatureError when the mesh has no candidate axis. */
        std::vector<DetectedPeg> detectPegs(const TriangleMesh &mesh, const FeatureTolerances &tol = {});
    } // namespace features
} // namespace ompl_semantic
