#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "ompl_semantic/environment/Mesh.h"
#include "ompl_semantic/polygon/Polygon2D.h"

namespace ompl_semantic
{
    namespace features
    {
        /** \brief A closed 2D polygon (last vertex joins the first), without repeated or collinear vertices. */
        using Loop2D = polygon::Ring;

        /** \brief The cross-section of a mesh by one plane, in the plane's 2D coordinates. */
        struct Slice
        {
            /** \brief Closed boundary loops; \a outer[i] is true for a loop that bounds material from outside
                (nested inside an even number of other loops), false for the boundary of a cavity. Loops bounding
                material are counter-clockwise, cavity loops clockwise. */
            std::vector<Loop2D> loops;
            std::vector<bool> outer;
            /** \brief Chains of the section that could not be closed (the mesh is open at this height). */
            std::size_t openChains = 0;

            /** \brief Point-in-material test: inside an odd number of loops. */
            bool inMaterial(const Eigen::Vector2d &p) const;
            /** \brief Smallest distance from \a p to any boundary segment (infinity when there are none). */
            double distanceToBoundary(const Eigen::Vector2d &p) const;
        };

        /** \brief Slices \a mesh (in its own frame) by the plane z = \a height of \a frame (a pose of the plane in the
            mesh frame: its z axis is the plane normal), and returns the section in the frame's xy coordinates.
            Robust to duplicated vertices and split faces (segment ends are joined by position within
            \a tolerance, metres), to triangle orientation (loops are oriented by nesting, not by normals) and
            to small gaps of non-watertight meshes (chain ends closer than 100 tolerances are joined). Vertices
            lying exactly on the plane count as above it. */
        Slice sliceMesh(const TriangleMesh &mesh, const Eigen::Isometry3d &frame, double height,
                        double tolerance = 1e-7);

        /** \brief Signed area of a loop (positive when counter-clockwise). */
        inline double loopArea(const Loop2D &loop)
        {
            return polygon::signedArea(loop);
        }
        /** \brief Area centroid of a loop (sums about its first vertex, which keeps the rounding small for a loop
            far from the mesh origin). */
        inline Eigen::Vector2d loopCentroid(const Loop2D &loop)
        {
            return polygon::areaCentroid(loop, loop.empty() ? Eigen::Vector2d(0, 0) : loop[0]);
        }
        /** \brief Even-odd point-in-polygon test. */
        inline bool loopContains(const Loop2D &loop, const Eigen::Vector2d &p)
        {
            return polygon::contains(loop, p);
        }
        /** \brief Removes vertices closer than \a tolerance to the previous one and vertices that lie within
            \a tolerance of the segment joining their neighbours. */
        Loop2D simplifyLoop(const Loop2D &loop, double tolerance);
        /** \brief A point strictly inside the loop, far from its boundary (the centroid when it is inside). */
        Eigen::Vector2d interiorPoint(const Loop2D &loop);
        /** \brief Smallest distance from \a p to the loop's boundary. */
        inline double distanceToLoop(const Loop2D &loop, const Eigen::Vector2d &p)
        {
            return polygon::boundaryDistance(loop, p);
        }

        /** \brief A right-handed frame whose z axis is \a axis, whose origin is \a origin, and whose x axis is the
            mesh x axis projected onto the plane (or y when the axis is close to x). */
        Eigen::Isometry3d frameFromAxis(const Eigen::Vector3d &axis, const Eigen::Vector3d &origin = Eigen::Vector3d::Zero());
    }  // namespace features
}  // namespace ompl_semantic
