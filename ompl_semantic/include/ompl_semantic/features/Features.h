#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ompl_semantic/environment/Mesh.h"
#include "ompl_semantic/features/SectionFit.h"
#include "ompl_semantic/features/Slice.h"

namespace ompl_semantic
{
    namespace features
    {
        /** \brief A mesh whose features cannot be recognised (no hole where one is asked for, an ambiguous axis, an
            open mesh...). The message says what and where, in millimetres; callers add the file and body. */
        class FeatureError : public std::runtime_error
        {
        public:
            using std::runtime_error::runtime_error;
        };

        /** \brief A prism-like mesh whose axis cannot be decided (a cube: its section is the same along three axes). */
        class AmbiguousAxisError : public FeatureError
        {
        public:
            using FeatureError::FeatureError;
        };

        /** \brief A candidate axis: the normal of large planar faces (sign canonical: its largest component is
            positive), with the total area of the faces that share it. */
        struct CandidateAxis
        {
            Eigen::Vector3d axis;
            double area = 0.0;
        };

        /** \brief Normals of the planar faces that cover at least \a minFraction of the mesh's area, clustered
            within 0.1 degree (unoriented), largest area first, at most \a maxAxes. */
        std::vector<CandidateAxis> candidateAxes(const TriangleMesh &mesh, double minFraction = 0.02,
                                                 std::size_t maxAxes = 16);

        /** \brief A prismatic hole of a mesh, in the mesh frame. */
        struct HoleFeature
        {
            std::string name;  ///< hole1, hole2, ... in a deterministic order
            /** \brief Origin at the centre of the opening; z axis = opening direction (out of the hole); the section
                lies in the frame's xy plane, centred on the origin. */
            Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
            SectionFit section;  ///< centred (section.center = 0) in the frame's xy coordinates
            double depth = 0.0;  ///< from the opening to the floor (to the other opening when through)
            bool through = false;
            Eigen::Vector3d openingDirection() const { return frame.linear().col(2); }
            /** \brief One line: "hole1: axis (0, 0, 1) at (0, 0, 8.99) mm, circle d=8.100 mm, through, depth 8.99 mm". */
            std::string describe() const;
        };

        /** \brief Finds the prismatic holes of a mesh, blind and through: along each candidate axis the mesh is
            sliced between every pair of consecutive vertex levels (three slices per interval, so that only
            intervals whose section is constant count); a cavity loop (a boundary nested inside material) that stays
            the same over consecutive intervals and has no material beyond one end (blind) or either end (through)
            is a hole. Its section is classified and its depth measured between the interval ends. Closed cavities
            (no opening) are not holes.
            \throws FeatureError when the mesh has no candidate axis or its sections do not close. */
        std::vector<HoleFeature> detectHoles(const TriangleMesh &mesh, const FeatureTolerances &tol = {});

        /** \brief A hole as a scene declares it, in the mesh frame. */
        struct DeclaredHole
        {
            std::string name;
            Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();  ///< as HoleFeature::frame
            Section2D section;                                         ///< in the frame's xy plane, centred
            double depth = 0.0;                                        ///< ignored when through
            bool through = false;
        };

        /** \brief Checks a declared hole against the mesh: just outside the opening there is no material over the
            section; from the opening to the declared depth the section (shrunk by the tolerance) is free of material
            and enclosed by walls (its centre lies inside a cavity of each slice); a blind hole has material just
            below its floor; a through hole has no floor before the far side of the part.
            \returns the through depth measured for a through hole, else the declared depth.
            \throws FeatureError whose message says where the declaration contradicts the mesh
            ("material at depth 3.200 mm"). */
        double verifyHole(const TriangleMesh &mesh, const DeclaredHole &hole, const FeatureTolerances &tol = {});

        /** \brief What a movable prism-like mesh is, in its body frame. */
        struct PegFeature
        {
            Eigen::Vector3d axis;               ///< the prism axis (canonical sign)
            Eigen::Vector3d origin;             ///< on the axis, at the middle of the prismatic part
            Eigen::Isometry3d sectionFrame;     ///< z = axis, origin on the axis: the frame of \a section
            SectionFit section;                 ///< centred on the axis
            double prismLength = 0.0;           ///< length over which the section is constant
            double length = 0.0;                ///< the mesh's extent along the axis
            Eigen::Vector3d pointingDirection;  ///< the leading face's outward direction
            Eigen::Vector3d symmetricVector;    ///< in the section plane, towards the section's first vertex
            std::string shape;                  ///< Section2D's shape name (cylinder, cuboid, hexagonal_prism, ...)
        };

        /** \brief Infers the prism axis of a mesh: along each candidate axis, the longest run of slices with one
            constant section (one material loop, no cavity); the axis with the longest run wins. The leading face is
            the end that extends further beyond the prismatic part (a tip or a longer chamfer), the -axis end when
            both ends are alike (as the generated prisms, which lead with their -z cap).
            \throws FeatureError when no axis has a constant section; AmbiguousAxisError when two axes' runs are
            equally long within the tolerance (a cube, a flat square plate). */
        PegFeature inferPeg(const TriangleMesh &mesh, const FeatureTolerances &tol = {});

        /** \brief Millimetres with 3 decimals, for messages. */
        std::string mm(double metres);
    }  // namespace features
}  // namespace ompl_semantic
