#pragma once

#include <string>

#include <Eigen/Geometry>

#include "ompl_semantic/environment/Mesh.h"
#include "ompl_semantic/features/Slice.h"

namespace ompl_semantic
{
    namespace features
    {
        /** \brief Tolerances of feature recognition. A length tolerance is max(absolute, relative x size of the
            feature), so that one setting serves a 4 mm Factory peg and a 240 mm AGH board alike. */
        struct FeatureTolerances
        {
            /** \brief Metres. Mesh files often store 6 decimals (1 um in metres, OBJ exports), so coordinates carry
                up to 0.5 um of rounding: deviations below 2 um are noise. */
            double absolute = 2e-6;
            /** \brief Fraction of the feature's circumradius. */
            double relative = 5e-4;
            /** \brief A regular polygon with at least this many sides is a tessellated circle (its sides deviate from
                the circumscribed circle by less than 1.3 % of the radius). */
            int circleSides = 20;
            double length(double size) const { return std::max(absolute, relative * size); }
        };

        /** \brief What a 2D cross-section is, with its measured parameters. */
        struct SectionFit
        {
            enum class Kind
            {
                Circle,     ///< a tessellated circle: radius = circumradius of its sides vertices, sides = facets
                Regular,    ///< a regular polygon: sides, circumradius, rotation of its first vertex
                Rectangle,  ///< size (width along rotation, height), rotation of the width axis in [0, pi)
                Convex,     ///< another convex polygon
                NonConvex   ///< a simple non-convex polygon (a cross, a key, a U)
            };
            Kind kind = Kind::NonConvex;
            Eigen::Vector2d center{0, 0};  ///< in the coordinates of the loop that was classified
            double radius = 0.0;           ///< circle radius, regular circumradius, else circumradius about center
            int sides = 0;                 ///< circle facets, polygon sides, else the outline's vertex count
            double rotation = 0.0;         ///< see Kind; reduced to one symmetry period
            Eigen::Vector2d size{0, 0};    ///< rectangle width and height; else the bounding box in the loop frame
            Loop2D outline;                ///< simplified, counter-clockwise, relative to center
            double area = 0.0;
            double residual = 0.0;  ///< largest deviation of the outline's vertices from the ideal shape (metres)

            /** \brief circle, regular, rectangle, convex, non_convex. */
            std::string kindName() const;
            /** \brief One line for users, in millimetres and degrees: "circle d=8.100 mm (64 facets)". */
            std::string describe() const;
            /** \brief The section as the environment model's Section2D, centred, in the same orientation (a convex or
                non-convex polygon: its outline as is).
                \throws std::invalid_argument if the outline is not a simple polygon. */
            Section2D toSection2D() const;
            /** \brief The section expressed in coordinates rotated by \a angle and mirrored in y when \a mirror (as when
                its frame is turned upside down). */
            SectionFit transformed(double angle, bool mirror) const;
            /** \brief Semantic shape name of a prism with this section (Section2D::shapeName's names;
                non-convex: polygon_prism). */
            std::string shapeName() const;
        };

        /** \brief Classifies a closed 2D loop (either orientation). */
        SectionFit classifySection(const Loop2D &loop, const FeatureTolerances &tol = {});

        /** \brief The largest distance from a vertex of either outline to the other outline (both relative to their
            centres when \a centred, else as given). */
        double outlineDistance(const Loop2D &a, const Loop2D &b);
    }  // namespace features
}  // namespace ompl_semantic
