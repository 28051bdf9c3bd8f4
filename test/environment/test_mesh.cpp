// Parametric solids, 2D sections and mesh files (ompl_semantic/environment/Mesh.h).
#include <cmath>
#include <regex>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "TestUtil.h"
#include "ompl_semantic/environment/InputError.h"
#include "ompl_semantic/environment/Mesh.h"

using namespace ompl_semantic;
using ompl_semantic_test::ScratchDir;
using ::testing::HasSubstr;

namespace
{
    double regularArea(int n, double r)
    {
        return 0.5 * n * r * r * std::sin(2.0 * M_PI / n);
    }

    void expectRelNear(double actual, double expected, double rel = 1e-6)
    {
        EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << "actual " << actual << " expected " << expected;
    }

    void expectSolid(const TriangleMesh &m, double volume, double rel = 1e-6)
    {
        EXPECT_TRUE(m.isWatertight());
        EXPECT_EQ(m.degenerateTriangles(), 0u);
        expectRelNear(m.volume(), volume, rel);
    }

    HoleCut hole(const std::string &name, const Section2D &s, Eigen::Vector2d at, double depth, bool through = false)
    {
        HoleCut h;
        h.name = name;
        h.section = s;
        h.center = at;
        h.depth = depth;
        h.through = through;
        return h;
    }

    std::vector<HoleCut> fourHoles(bool through)
    {
        // The shipped shape sorter's holes.
        return {hole("cyl", Section2D::circle(0.0154, 32), {-0.05, -0.05}, 0.05, through),
                hole("box", Section2D::rectangle(0.0308, 0.0208), {0.05, -0.05}, 0.05, through),
                hole("pent", Section2D::regular(5, 0.0176), {-0.05, 0.05}, 0.05, through),
                hole("tri", Section2D::regular(3, 0.019), {0.05, 0.05}, 0.05, through)};
    }
}  // namespace

// ------------------------------------------------------------------------------------------------
// Parametric solids

TEST(ParametricSolid, Box)
{
    const TriangleMesh m = makeBox({0.03, 0.02, 0.04});
    expectSolid(m, 0.03 * 0.02 * 0.04);
    const auto b = m.bounds();
    EXPECT_NEAR(b.min().x(), -0.015, 1e-12);
    EXPECT_NEAR(b.max().z(), 0.02, 1e-12);
    EXPECT_NEAR(m.radius(), 0.5 * std::sqrt(0.03 * 0.03 + 0.02 * 0.02 + 0.04 * 0.04), 1e-12);
}

TEST(ParametricSolid, PrismCircle)
{
    for (int segments : {3, 8, 32, 100})
    {
        SCOPED_TRACE(segments);
        const Section2D s = Section2D::circle(0.015, segments);
        const TriangleMesh m = makePrism(s, 0.04);
        // The tessellated polygon's area, not pi r^2.
        expectSolid(m, regularArea(segments, 0.015) * 0.04);
        expectRelNear(s.area(), regularArea(segments, 0.015));
        EXPECT_EQ(s.shapeName(), "cylinder");
        EXPECT_EQ(s.symmetryOrder(), 0);
    }
}

TEST(ParametricSolid, PrismRegular)
{
    for (int n : {3, 4, 5, 6})
    {
        SCOPED_TRACE(n);
        for (double rotation : {0.0, 0.3})
        {
            const Section2D s = Section2D::regular(n, 0.018, rotation);
            expectSolid(makePrism(s, 0.04), regularArea(n, 0.018) * 0.04);
            EXPECT_EQ(s.symmetryOrder(), n);
            EXPECT_NEAR(s.circumradius(), 0.018, 1e-12);
        }
    }
    EXPECT_EQ(Section2D::regular(3, 1.0).shapeName(), "triangular_prism");
    EXPECT_EQ(Section2D::regular(5, 1.0).shapeName(), "pentagonal_prism");
    EXPECT_EQ(Section2D::regular(6, 1.0).shapeName(), "hexagonal_prism");
}

TEST(ParametricSolid, PrismRectangle)
{
    const Section2D s = Section2D::rectangle(0.03, 0.02);
    expectSolid(makePrism(s, 0.04), 0.03 * 0.02 * 0.04);
    EXPECT_EQ(s.shapeName(), "cuboid");
    EXPECT_EQ(s.symmetryOrder(), 2);
    EXPECT_EQ(Section2D::rectangle(0.02, 0.02).symmetryOrder(), 4);
}

TEST(ParametricSolid, PrismPolygon)
{
    // An irregular convex pentagon, given clockwise: polygon() must reorder it and centre it on its centroid.
    std::vector<Eigen::Vector2d> cw = {{0, 0}, {0, 0.02}, {0.01, 0.03}, {0.03, 0.02}, {0.03, 0}};
    const double area = 0.03 * 0.02 + 0.5 * 0.03 * 0.01;  // rectangle + triangle on top
    const Section2D s = Section2D::polygon(cw);
    expectRelNear(s.area(), area);
    Eigen::Vector2d centroid(0, 0);
    double a = 0;
    for (std::size_t i = 0; i < s.vertices.size(); ++i)
    {
        const auto &p = s.vertices[i], &q = s.vertices[(i + 1) % s.vertices.size()];
        const double w = p.x() * q.y() - p.y() * q.x();
        centroid += (p + q) * w;
        a += w;
    }
    centroid /= 3 * a;
    EXPECT_LT(centroid.norm(), 1e-12);
    expectSolid(makePrism(s, 0.05), area * 0.05);
    EXPECT_EQ(s.shapeName(), "polygon_prism");
    EXPECT_EQ(s.symmetryOrder(), 1);
}

TEST(ParametricSolid, TippedPrism)
{
    const double L = 0.14, tip = 0.015;
    const Section2D c = Section2D::circle(0.005, 32);
    const TriangleMesh pen = makeTippedPrism(c, L, tip);
    expectSolid(pen, c.area() * (L - tip) + c.area() * tip / 3.0);
    EXPECT_NEAR(pen.bounds().min().z(), -L / 2, 1e-12);
    EXPECT_NEAR(pen.bounds().max().z(), L / 2, 1e-12);
    const Section2D sq = Section2D::regular(4, 0.01);
    expectSolid(makeTippedPrism(sq, 0.1, 0.03), sq.area() * 0.07 + sq.area() * 0.01);
}

TEST(ParametricSolid, BlockOneBlindHole)
{
    const Eigen::Vector3d size(0.04, 0.04, 0.11);
    const Section2D s = Section2D::circle(0.00515, 32);
    const TriangleMesh m = makeBlockWithHoles(size, {hole("slot", s, {0, 0}, 0.1)});
    expectSolid(m, size.prod() - s.area() * 0.1);
}

TEST(ParametricSolid, BlockOneThroughHole)
{
    const Eigen::Vector3d size(0.04, 0.05, 0.02);
    const Section2D s = Section2D::regular(6, 0.01, 0.2);
    const TriangleMesh m = makeBlockWithHoles(size, {hole("hex", s, {0.003, -0.004}, 0.0, true)});
    expectSolid(m, size.prod() - s.area() * size.z());
}

TEST(ParametricSolid, BlockFourBlindHoles)
{
    const Eigen::Vector3d size(0.2, 0.2, 0.06);
    double cut = 0;
    for (const auto &h : fourHoles(false))
        cut += h.section.area() * h.depth;
    expectSolid(makeBlockWithHoles(size, fourHoles(false)), size.prod() - cut);
}

TEST(ParametricSolid, BlockFourThroughHoles)
{
    const Eigen::Vector3d size(0.2, 0.2, 0.06);
    double cut = 0;
    for (const auto &h : fourHoles(true))
        cut += h.section.area() * size.z();
    expectSolid(makeBlockWithHoles(size, fourHoles(true)), size.prod() - cut);
}

TEST(ParametricSolid, BlockMixedBlindAndThrough)
{
    auto holes = fourHoles(false);
    holes[1].through = true;
    holes[3].through = true;
    const Eigen::Vector3d size(0.2, 0.2, 0.06);
    double cut = 0;
    for (const auto &h : holes)
        cut += h.section.area() * (h.through ? size.z() : h.depth);
    expectSolid(makeBlockWithHoles(size, holes), size.prod() - cut);
}

TEST(ParametricSolid, NoHolesIsABox)
{
    expectSolid(makeBlockWithHoles({0.1, 0.2, 0.3}, {}), 0.1 * 0.2 * 0.3);
}

// ------------------------------------------------------------------------------------------------
// Degenerate input

TEST(ParametricSolidErrors, BadSections)
{
    EXPECT_THROW(Section2D::circle(0.0, 32), std::invalid_argument);
    EXPECT_THROW(Section2D::circle(-1.0, 32), std::invalid_argument);
    EXPECT_THROW(Section2D::circle(1.0, 2), std::invalid_argument);
    EXPECT_THROW(Section2D::circle(std::nan(""), 8), std::invalid_argument);
    EXPECT_THROW(Section2D::regular(2, 1.0), std::invalid_argument);
    EXPECT_THROW(Section2D::regular(5, 0.0), std::invalid_argument);
    EXPECT_THROW(Section2D::rectangle(0.0, 1.0), std::invalid_argument);
    EXPECT_THROW(Section2D::rectangle(1.0, -1.0), std::invalid_argument);
    EXPECT_THROW(Section2D::polygon({{0, 0}, {1, 0}}), std::invalid_argument);
    EXPECT_THROW(Section2D::polygon({{0, 0}, {1, 0}, {2, 0}}), std::invalid_argument);  // zero area
    // Not simple (a bow tie); a simple non-convex polygon (an arrow head) and a collinear vertex are accepted
    // since issue 11, the latter handled by the general (non-convex) algorithms.
    EXPECT_THROW(Section2D::polygon({{0, 0}, {2, 2}, {2, 0}, {0, 2}}), std::invalid_argument);
    EXPECT_FALSE(Section2D::polygon({{0, 0}, {2, 1}, {0, 2}, {0.5, 1}}).convex);
    EXPECT_FALSE(Section2D::polygon({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}).convex);
    EXPECT_TRUE(Section2D::polygon({{0, 0}, {2, 0}, {2, 2}, {0, 2}}).convex);
}

TEST(ParametricSolidErrors, BadSolids)
{
    const Section2D s = Section2D::circle(0.01, 16);
    EXPECT_THROW(makePrism(s, 0.0), std::invalid_argument);
    EXPECT_THROW(makePrism(s, -1.0), std::invalid_argument);
    EXPECT_THROW(makeBox({0.0, 1.0, 1.0}), std::invalid_argument);
    EXPECT_THROW(makeBox({1.0, 1.0, 0.0}), std::invalid_argument);
    EXPECT_THROW(makeTippedPrism(s, 0.1, 0.1), std::invalid_argument);
    EXPECT_THROW(makeTippedPrism(s, 0.1, 0.0), std::invalid_argument);
    EXPECT_THROW(makeTippedPrism(s, 0.1, 0.2), std::invalid_argument);
    EXPECT_THROW(makeBlockWithHoles({0.0, 0.1, 0.1}, {}), std::invalid_argument);
}

TEST(ParametricSolidErrors, OverlappingHoles)
{
    const Section2D s = Section2D::circle(0.01, 16);
    EXPECT_THROW(makeBlockWithHoles({0.1, 0.1, 0.05}, {hole("a", s, {0, 0}, 0.02), hole("b", s, {0.015, 0}, 0.02)}),
                 std::invalid_argument);
    // The same hole twice.
    EXPECT_THROW(makeBlockWithHoles({0.1, 0.1, 0.05}, {hole("a", s, {0, 0}, 0.02), hole("b", s, {0, 0}, 0.02)}),
                 std::invalid_argument);
}

TEST(ParametricSolidErrors, HoleOutsideBlock)
{
    const Section2D s = Section2D::circle(0.01, 16);
    try
    {
        makeBlockWithHoles({0.1, 0.1, 0.05}, {hole("far", s, {0.2, 0}, 0.02)});
        FAIL() << "no exception";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("far"));
    }
    // Crossing the side face.
    EXPECT_THROW(makeBlockWithHoles({0.1, 0.1, 0.05}, {hole("edge", s, {0.045, 0}, 0.02)}), std::invalid_argument);
    // Larger than the block.
    EXPECT_THROW(makeBlockWithHoles({0.01, 0.01, 0.05}, {hole("big", s, {0, 0}, 0.02)}), std::invalid_argument);
}

TEST(ParametricSolidErrors, BlindHoleDepth)
{
    const Section2D s = Section2D::circle(0.01, 16);
    EXPECT_THROW(makeBlockWithHoles({0.1, 0.1, 0.05}, {hole("deep", s, {0, 0}, 0.05)}), std::invalid_argument);
    EXPECT_THROW(makeBlockWithHoles({0.1, 0.1, 0.05}, {hole("deeper", s, {0, 0}, 0.06)}), std::invalid_argument);
    EXPECT_THROW(makeBlockWithHoles({0.1, 0.1, 0.05}, {hole("flat", s, {0, 0}, 0.0)}), std::invalid_argument);
    // A through hole ignores depth.
    EXPECT_NO_THROW(makeBlockWithHoles({0.1, 0.1, 0.05}, {hole("thru", s, {0, 0}, 0.0, true)}));
}

// ------------------------------------------------------------------------------------------------
// Sections

TEST(Section, ClearanceOfMatchingRegularPolygons)
{
    struct Case
    {
        int sides;
        double inner, outer;
    };
    for (const Case &c : {Case{3, 0.018, 0.019}, Case{4, 0.02, 0.021}, Case{5, 0.017, 0.0176}, Case{6, 0.01, 0.0102}})
    {
        SCOPED_TRACE(c.sides);
        const double apothemGap = (c.outer - c.inner) * std::cos(M_PI / c.sides);
        double angle = -1;
        // The inner one starts rotated: the best roll brings it back into line.
        const double clearance =
            sectionClearance(Section2D::regular(c.sides, c.inner, 0.1), Section2D::regular(c.sides, c.outer), &angle);
        EXPECT_NEAR(clearance, apothemGap, 1e-6 * c.outer);
        const Section2D rolled = Section2D::regular(c.sides, c.inner, 0.1).rotated(angle);
        // rolled's first vertex is aligned with a vertex of the outer polygon (modulo the symmetry).
        const double a = std::atan2(rolled.vertices[0].y(), rolled.vertices[0].x());
        const double period = 2 * M_PI / c.sides;
        const double off = std::remainder(a, period);
        EXPECT_NEAR(off, 0.0, 1e-4);
    }
}

TEST(Section, ClearanceOfShippedFits)
{
    // Circle in circle (both 32-gons): the apothem gap.
    EXPECT_NEAR(sectionClearance(Section2D::circle(0.015, 32), Section2D::circle(0.0154, 32)),
                0.0004 * std::cos(M_PI / 32), 1e-8);
    // Cuboid 30 x 20 in 30.8 x 20.8.
    EXPECT_NEAR(sectionClearance(Section2D::rectangle(0.03, 0.02), Section2D::rectangle(0.0308, 0.0208)), 0.0004, 1e-8);
    // Too large: negative.
    EXPECT_LT(sectionClearance(Section2D::regular(5, 0.018), Section2D::regular(5, 0.0176)), 0.0);
    // A triangle does not fit in a slightly larger square with a smaller apothem... but a small one does.
    EXPECT_GT(sectionClearance(Section2D::regular(3, 0.005), Section2D::rectangle(0.02, 0.02)), 0.0);
}

TEST(Section, MinWidth)
{
    EXPECT_NEAR(Section2D::rectangle(0.03, 0.02).minWidth(), 0.02, 1e-12);
    EXPECT_NEAR(Section2D::regular(3, 0.018).minWidth(), 1.5 * 0.018, 1e-12);                       // height
    EXPECT_NEAR(Section2D::regular(4, 0.01).minWidth(), 2 * 0.01 * std::cos(M_PI / 4), 1e-12);      // side
    EXPECT_NEAR(Section2D::regular(5, 0.017).minWidth(), 0.017 * (1 + std::cos(M_PI / 5)), 1e-12);  // 30.75 mm
    EXPECT_NEAR(Section2D::regular(6, 0.01).minWidth(), 2 * 0.01 * std::cos(M_PI / 6), 1e-12);      // across flats
    EXPECT_NEAR(Section2D::circle(0.005, 32).minWidth(), 0.01 * std::cos(M_PI / 32), 1e-12);        // 9.98 mm
    // Rotation does not change the width.
    EXPECT_NEAR(Section2D::regular(5, 0.017, 0.7).minWidth(), 0.017 * (1 + std::cos(M_PI / 5)), 1e-12);
}

TEST(Section, SignedDistance)
{
    const Section2D r = Section2D::rectangle(2.0, 1.0);
    EXPECT_NEAR(r.signedDistance({0, 0}), 0.5, 1e-12);
    EXPECT_NEAR(r.signedDistance({0.8, 0}), 0.2, 1e-12);
    EXPECT_NEAR(r.signedDistance({0, 0.4}), 0.1, 1e-12);
    EXPECT_NEAR(r.signedDistance({2, 0}), -1.0, 1e-12);
    EXPECT_NEAR(r.signedDistance({0, -1}), -0.5, 1e-12);
    EXPECT_NEAR(r.signedDistance({2, 1.5}), -std::sqrt(2.0), 1e-12);  // off a corner
    EXPECT_NEAR(r.signedDistance({1, 0}), 0.0, 1e-12);                // on the boundary
    EXPECT_TRUE(r.contains({0.99, 0.49}));
    EXPECT_FALSE(r.contains({1.01, 0}));
    EXPECT_FALSE(r.contains({1, 0}));
    const Section2D c = Section2D::circle(1.0, 64);
    EXPECT_NEAR(c.signedDistance({0, 0}), std::cos(M_PI / 64), 1e-12);
    EXPECT_NEAR(c.signedDistance({3, 0}), -2.0, 1e-12);
    const Section2D t = Section2D::regular(3, 1.0);
    EXPECT_NEAR(t.signedDistance({0, 0}), 0.5, 1e-12);
    EXPECT_NEAR(t.signedDistance({2, 0}), -1.0, 1e-12);  // beyond the vertex at (1, 0)
}

// ------------------------------------------------------------------------------------------------
// Mesh files

class MeshFormat : public ::testing::TestWithParam<std::pair<std::string, std::string>>
{
};

TEST_P(MeshFormat, RoundTrip)
{
    const auto [format, ext] = GetParam();
    ScratchDir dir;
    const TriangleMesh original = makeBlockWithHoles({0.2, 0.2, 0.06}, fourHoles(false));
    const std::string path = dir.file("mesh." + ext);
    ASSERT_NO_THROW(saveMeshFile(original, path, format));
    TriangleMesh loaded;
    ASSERT_NO_THROW(loaded = loadMeshFile(path));
    EXPECT_EQ(loaded.triangles.size(), original.triangles.size());
    // Written as float.
    EXPECT_NEAR(loaded.volume(), original.volume(), 1e-5 * original.volume());
    EXPECT_TRUE(loaded.bounds().isApprox(original.bounds(), 1e-5));
    if (format != "stl")  // STL: see MeshFile.StlVerticesAreJoined
        EXPECT_TRUE(loaded.isWatertight()) << format;
    else
    {
        TriangleMesh welded = loaded;
        welded.weld();
        EXPECT_TRUE(welded.isWatertight());
    }
    // Scaled on load.
    const TriangleMesh mm = loadMeshFile(path, 1000.0);
    EXPECT_NEAR(mm.volume(), original.volume() * 1e9, 1e-5 * original.volume() * 1e9);
}

INSTANTIATE_TEST_SUITE_P(Formats, MeshFormat,
                         ::testing::Values(std::make_pair(std::string("stl"), std::string("stl")),
                                           std::make_pair(std::string("obj"), std::string("obj")),
                                           std::make_pair(std::string("ply"), std::string("ply")),
                                           std::make_pair(std::string("collada"), std::string("dae"))),
                         [](const auto &info) { return info.param.first; });

TEST(MeshFile, StlVerticesAreJoined)
{
    ScratchDir dir;
    const TriangleMesh box = makeBox({0.01, 0.02, 0.03});
    for (const std::string format : {"stl", "stlb"})
    {
        SCOPED_TRACE(format);
        const std::string path = dir.file(format + ".stl");
        saveMeshFile(box, path, format);
        const TriangleMesh loaded = loadMeshFile(path);
        EXPECT_EQ(loaded.vertices.size(), box.vertices.size());
        EXPECT_TRUE(loaded.isWatertight());
    }
    const TriangleMesh peg = loadMeshFile(ompl_semantic_test::sharedDir() + "/external/agh-ceai-scene_props/pegs/4gon_peg.stl");
    EXPECT_EQ(peg.vertices.size(), 8u);
    EXPECT_TRUE(peg.isWatertight());
}

TEST(MeshFile, ExternalFactoryObjInMetres)
{
    const std::string path =
        ompl_semantic_test::sharedDir() + "/external/isaacgymenvs-factory/factory_rectangular_peg_12mm_loose_subdiv_3x.obj";
    const TriangleMesh m = loadMeshFile(path);
    ASSERT_FALSE(m.triangles.empty());
    const Eigen::Vector3d size = m.bounds().sizes();
    // A ~12 x 8 mm peg, 50 mm long.
    EXPECT_NEAR(size.x(), 0.01196, 2e-4);
    EXPECT_NEAR(size.y(), 0.00791, 2e-4);
    EXPECT_NEAR(size.z(), 0.05, 2e-4);
    EXPECT_GT(std::abs(m.volume()), 0.5 * size.prod());
    EXPECT_LT(std::abs(m.volume()), 1.01 * size.prod());
}

TEST(MeshFile, ExternalAghStlInMillimetres)
{
    const std::string dir = ompl_semantic_test::sharedDir() + "/external/agh-ceai-scene_props/";
    const TriangleMesh box = loadMeshFile(dir + "holes/4gon_box_t10mm.stl", 0.001);
    // 60 x 60 x 50 mm.
    const Eigen::Vector3d size = box.bounds().sizes();
    EXPECT_NEAR(size.x(), 0.06, 1e-3);
    EXPECT_NEAR(size.y(), 0.06, 1e-3);
    EXPECT_NEAR(size.z(), 0.05, 1e-3);
    EXPECT_GT(std::abs(box.volume()), 0.0);
    EXPECT_LT(std::abs(box.volume()), size.prod());
    const TriangleMesh raw = loadMeshFile(dir + "holes/4gon_box_t10mm.stl");
    EXPECT_NEAR(raw.bounds().sizes().x(), 60.0, 1.0);  // unscaled: millimetres
    const TriangleMesh peg = loadMeshFile(dir + "pegs/4gon_peg.stl", 0.001);
    EXPECT_NEAR(peg.bounds().sizes().z(), 0.1, 1e-3);
    EXPECT_GT(peg.bounds().sizes().x(), 0.01);
    EXPECT_LT(peg.bounds().sizes().x(), 0.05);
    EXPECT_GT(std::abs(peg.volume()), 0.0);
}

namespace
{
    void expectLoadError(const std::string &path, const std::string &detail)
    {
        try
        {
            loadMeshFile(path);
            ADD_FAILURE() << "no exception for " << path;
        }
        catch (const InputError &e)
        {
            EXPECT_THAT(e.what(), HasSubstr(path));
            EXPECT_EQ(e.where().file, path);
            EXPECT_THAT(e.what(), ::testing::ContainsRegex(detail)) << e.what();
        }
        catch (const std::exception &e)
        {
            ADD_FAILURE() << "not an InputError for " << path << ": " << e.what();
        }
    }
}  // namespace

TEST(MeshFileErrors, MissingFile)
{
    ScratchDir dir;
    expectLoadError(dir.file("nope.stl"), "does not exist");
}

TEST(MeshFileErrors, Directory)
{
    ScratchDir dir;
    std::filesystem::create_directories(dir.file("adir.stl"));
    expectLoadError(dir.file("adir.stl"), "directory");
}

TEST(MeshFileErrors, EmptyFile)
{
    ScratchDir dir;
    expectLoadError(dir.write("empty.stl", ""), "empty");
    expectLoadError(dir.write("empty.obj", ""), "empty");
}

TEST(MeshFileErrors, NotAMesh)
{
    ScratchDir dir;
    expectLoadError(dir.write("text.stl", "this is not a mesh\njust some words\n"), "assimp|no triangles");
    expectLoadError(dir.write("text.ply", "hello\n"), "assimp|no triangles");
    expectLoadError(dir.write("text.dae", "<not really xml"), "assimp|no triangles");
    expectLoadError(dir.write("blob.xyzunknown", "some bytes"), "assimp|no triangles");
}

TEST(MeshFileErrors, NoTriangles)
{
    ScratchDir dir;
    expectLoadError(dir.write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no triangles|assimp");
    expectLoadError(dir.write("line.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n"), "no triangles|assimp");
    expectLoadError(dir.write("comment.obj", "# nothing here\n"), "no triangles|assimp");
}

TEST(MeshFileErrors, NonFiniteVertex)
{
    // assimp 5.2 reads "nan" and "inf" as non-finite numbers; the loader refuses them, naming the file and the vertex.
    ScratchDir dir;
    for (const char *bad : {"nan", "inf", "-inf"})
    {
        const std::string p = dir.write(std::string(bad[0] == '-' ? "minf" : bad) + ".obj",
                                        std::string("v 0 0 0\nv ") + bad + " 0 0\nv 0 1 0\nf 1 2 3\n");
        try
        {
            loadMeshFile(p);
            ADD_FAILURE() << "a vertex with " << bad << " was accepted";
        }
        catch (const InputError &e)
        {
            EXPECT_THAT(e.what(), HasSubstr(p + ": mesh vertex 2 has a NaN or infinite coordinate"));
        }
    }
}

TEST(ParametricSolidErrors, SectionBelowWeldTolerance)
{
    // A section smaller than the welding tolerance cannot be built into a solid: it is refused when the section is
    // made, before any mesh exists (the scene loader turns this into a located error).
    try
    {
        Section2D::circle(1e-12, 16);
        ADD_FAILURE() << "a 1e-12 m circle was accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("at least 1e-6 m"));
    }
    EXPECT_THROW(Section2D::regular(6, 1e-9), std::invalid_argument);
    EXPECT_THROW(Section2D::rectangle(0.01, 1e-9), std::invalid_argument);
}
