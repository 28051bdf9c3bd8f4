// Convex pieces of bodies for the swept test (ompl_semantic/validators/ConvexPieces.h).
#include <cmath>

#include <gtest/gtest.h>

#include "ompl_semantic/validators/ConvexPieces.h"

using namespace ompl_semantic;

namespace
{
    double polygonArea(const std::vector<Eigen::Vector2d> &p)
    {
        double a = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i)
            a += p[i].x() * p[(i + 1) % p.size()].y() - p[(i + 1) % p.size()].x() * p[i].y();
        return 0.5 * a;
    }

    bool convex(const std::vector<Eigen::Vector2d> &p)
    {
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const Eigen::Vector2d a = p[(i + 1) % p.size()] - p[i], b = p[(i + 2) % p.size()] - p[(i + 1) % p.size()];
            if (a.x() * b.y() - a.y() * b.x() < -1e-15)
                return false;
        }
        return true;
    }
}  // namespace

TEST(ConvexPieces, ParametricSolidsAreOnePiece)
{
    for (const TriangleMesh &m : {makeBox({0.03, 0.02, 0.04}), makePrism(Section2D::circle(0.005, 32), 0.14),
                                  makePrism(Section2D::regular(3, 0.018), 0.04),
                                  makeTippedPrism(Section2D::circle(0.005, 32), 0.14, 0.015)})
    {
        EXPECT_TRUE(isConvexMesh(m));
        const ConvexPieces c = convexPieces(m);
        EXPECT_EQ(c.kind, ConvexPieces::Kind::Convex);
        ASSERT_EQ(c.pieces.size(), 1u);
        // The support of the kept points is the mesh's in every direction.
        for (int k = 0; k < 200; ++k)
        {
            const Eigen::Vector3d d(std::cos(k * 0.7) * std::sin(k * 1.3), std::sin(k * 0.7) * std::sin(k * 1.3),
                                    std::cos(k * 1.3));
            double full = -1e300, kept = -1e300;
            for (const auto &v : m.vertices)
                full = std::max(full, v.dot(d));
            for (const auto &v : c.hull)
                kept = std::max(kept, v.dot(d));
            ASSERT_NEAR(full, kept, 1e-15);
        }
    }
}

TEST(ConvexPieces, SupportVerticesDropFlatPatchAndEdgeInteriors)
{
    // A box whose faces are split (T-junction-free) by its weld: the corners must remain, nothing else counts.
    TriangleMesh box = makeBox({0.02, 0.02, 0.02});
    const std::size_t corners = supportVertices(box).size();
    EXPECT_EQ(corners, 8u);
}

TEST(ConvexPieces, BlockWithHoleIsNotConvexAndGetsSurfaceTriangles)
{
    HoleCut h;
    h.name = "slot";
    h.section = Section2D::circle(0.00515, 16);
    h.depth = 0.05;
    const TriangleMesh block = makeBlockWithHoles({0.04, 0.04, 0.06}, {h});
    EXPECT_FALSE(isConvexMesh(block));
    const ConvexPieces c = convexPieces(block);
    EXPECT_EQ(c.kind, ConvexPieces::Kind::SurfaceTriangles);
    EXPECT_EQ(c.pieces.size(), block.triangles.size());
}

TEST(ConvexPartition, LShapeAndStarSplitIntoConvexPiecesOfTheSameArea)
{
    const std::vector<Eigen::Vector2d> L = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    std::vector<Eigen::Vector2d> star;
    for (int k = 0; k < 10; ++k)
    {
        const double r = k % 2 ? 0.4 : 1.0, a = k * M_PI / 5;
        star.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    for (const auto &poly : {L, star})
    {
        const auto pieces = convexPartition(poly);
        EXPECT_GE(pieces.size(), 2u);
        double area = 0.0;
        for (const auto &p : pieces)
        {
            EXPECT_TRUE(convex(p));
            EXPECT_GT(polygonArea(p), 0.0);
            area += polygonArea(p);
        }
        EXPECT_NEAR(area, polygonArea(poly), 1e-12);
    }
    EXPECT_EQ(convexPartition(L).size(), 2u);  // Hertel-Mehlhorn finds the optimum here
    // A convex polygon stays one piece; a clockwise one is refused.
    EXPECT_EQ(convexPartition({{0, 0}, {1, 0}, {1, 1}, {0, 1}}).size(), 1u);
    EXPECT_THROW(convexPartition({{0, 0}, {0, 1}, {1, 1}, {1, 0}}), std::invalid_argument);
    EXPECT_THROW(convexPartition({{0, 0}, {1, 0}}), std::invalid_argument);
}

TEST(ConvexPartition, PrismPiecesSpanTheLength)
{
    const auto pieces = prismPieces({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, 0.5);
    ASSERT_EQ(pieces.size(), 2u);
    for (const auto &p : pieces)
        for (const auto &v : p)
            EXPECT_NEAR(std::abs(v.z()), 0.25, 1e-15);
}
