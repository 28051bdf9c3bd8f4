#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "ompl_semantic/environment/Mesh.h"
#include "ompl_semantic/features/SectionFit.h"
#include "ompl_semantic/features/Slice.h"

namespace ompl_semantic
{
    namespace features
    {
        /** \brief Slicing machinery shared by hole and peg recognition (Features.cpp, Pegs.cpp); not a public API. */
        namespace detail
        {
            /** \brief The mesh cut along one axis: intervals between consecutive vertex levels (at most 96 equal ones
                when there are more levels), each sliced near its quarter points and at its middle. */
            struct AxisSlices
            {
                Eigen::Isometry3d frame; ///< frameFromAxis(axis): the slices are in its xy coordinates
                std::vector<double> lo, hi;
                std::vector<Slice> q1, mid, q3;
                double zMin = 0.0, zMax = 0.0;
                std::size_t open = 0; ///< slices with open chains
            };

            /** \brief Slices \a mesh along \a axis (see AxisSlices). */
            AxisSlices sliceAlong(const TriangleMesh &mesh, const Eigen::Vector3d &axis, const FeatureTolerances &tol);

            /** \brief Largest distance of a loop's vertex from its area centroid. */
            double loopReach(const Loop2D &l);

            /** \brief Same centroid and outline within four length tolerances of the larger loop. */
            bool sameLoop(const Loop2D &a, const Loop2D &b, const FeatureTolerances &tol);

            /** \brief Index of a loop of \a s that matches \a l with the same outer flag, or -1. */
            int findLoop(const Slice &s, const Loop2D &l, bool outer, const FeatureTolerances &tol);

            /** \brief The innermost loop of \a s containing \a p: -1 if none. */
            int innermost(const Slice &s, const Eigen::Vector2d &p);

            /** \brief "(x, y, z)" with 4 significant digits, each coordinate times \a scale. */
            char *fmt3(char *buf, std::size_t n, const Eigen::Vector3d &v, double scale);
        } // namespace detail
    }     // namespace features
} // namespace ompl_semantic
