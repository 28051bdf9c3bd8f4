// Pegs of parts (ompl_semantic/features/Pegs.h): verifyPeg and detectPegs on generated parts (a box with a prism glued
// on one face, as a CAD export of two solids touching at a face), bare prisms, a two-pin plug, a socket, and the
// external pegs of ../shared/external.
#include <cmath>
#include <cstdio>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "FeatureTestUtil.h"
#include "ompl_semantic/features/Pegs.h"

using namespace ompl_semantic;
using namespace ompl_semantic::features;
using feature_test::angleDeg;
using ::testing::HasSubstr;

namespace
{
    /** A generated part: a prism of \a section pointing along \a dir with its tip centre at \a tip, standing on a box
        (unless \a box is zero: a bare prism) whose face it stands on is \a box.x() by \a box.y() (in the peg frame's
        xy), \a box.z() deep, the peg at \a offset from the face's centre. */
    struct Part
    {
        TriangleMesh mesh;
        DeclaredPeg peg;
        bool shoulder = false;
    };

    Part pegOnBox(const Eigen::Vector3d &dir, const Eigen::Vector3d &tip, const Section2D &section, double length,
                  const Eigen::Vector3d &box, const Eigen::Vector2d &offset = {0, 0})
    {
        Part p;
        p.peg.name = "spigot";
        p.peg.frame = frameFromAxis(-dir, tip);
        p.peg.section = section;
        p.peg.length = length;
        p.mesh = makePrism(section, length).transformed(p.peg.frame * Eigen::Translation3d(0, 0, 0.5 * length));
        p.shoulder = box.z() > 0.0;
        if (p.shoulder)
            p.mesh.append(makeBox(box).transformed(
                p.peg.frame * Eigen::Translation3d(-offset.x(), -offset.y(), length + 0.5 * box.z())));
        return p;
    }

    Section2D cross()
    {
        const double a = 0.003, b = 0.009; // arms 6 mm wide, 18 mm across
        return Section2D::polygon({{a, -b},
                                   {a, -a},
                                   {b, -a},
                                   {b, a},
                                   {a, a},
                                   {a, b},
                                   {-a, b},
                                   {-a, a},
                                   {-b, a},
                                   {-b, -a},
                                   {-a, -a},
                                   {-a, -b}});
    }

    Section2D uShape()
    {
        return Section2D::polygon({{-0.008, -0.006},
                                   {0.008, -0.006},
                                   {0.008, 0.006},
                                   {0.004, 0.006},
                                   {0.004, -0.002},
                                   {-0.004, -0.002},
                                   {-0.004, 0.006},
                                   {-0.008, 0.006}});
    }

    /** A solid of revolution about z (one closed mesh, as a CAD export of a turned part): \a profile is (r, z) from
        the axis at the bottom up the outside to the axis at the top; \a n segments around. */
    TriangleMesh lathe(const std::vector<Eigen::Vector2d> &profile, int n)
    {
        TriangleMesh m;
        std::vector<int> first; // first vertex of each profile point's ring (one vertex on the axis)
        for (const auto &p : profile)
        {
            first.push_back(static_cast<int>(m.vertices.size()));
            const int k = p.x() > 0.0 ? n : 1;
            for (int i = 0; i < k; ++i)
                m.vertices.emplace_back(p.x() * std::cos(2 * M_PI * i / n), p.x() * std::sin(2 * M_PI * i / n), p.y());
        }
        auto at = [&](std::size_t j, int i) { return profile[j].x() > 0.0 ? first[j] + (i % n) : first[j]; };
        for (std::size_t j = 0; j + 1 < profile.size(); ++j)
            for (int i = 0; i < n; ++i)
            {
                const int a = at(j, i), b = at(j, i + 1), c = at(j + 1, i + 1), d = at(j + 1, i);
                if (a != b)
                    m.triangles.push_back({a, b, c});
                if (c != d)
                    m.triangles.push_back({a, c, d});
            }
        return m;
    }

    Eigen::Vector3d tilted()
    {
        return Eigen::Vector3d(1, -2, 2).normalized();
    }

    struct Case
    {
        std::string label;
        Part part;
        SectionFit::Kind kind;
    };

    std::vector<Case> cases()
    {
        const Eigen::Vector3d cube(0.08, 0.08, 0.08), box(0.06, 0.05, 0.04);
        const Eigen::Vector3d bare(0, 0, 0);
        return {
            // the cap: an 80 mm cube with a 20 mm circle peg along +y
            {"circle +y", pegOnBox({0, 1, 0}, {0, 0.06, 0}, Section2D::circle(0.01, 64), 0.02, cube),
             SectionFit::Kind::Circle},
            {"rectangle +x off-centre",
             pegOnBox({1, 0, 0}, {0.05, 0.01, -0.004}, Section2D::rectangle(0.016, 0.008), 0.02, box, {0.005, -0.007}),
             SectionFit::Kind::Rectangle},
            {"hexagon +z", pegOnBox({0, 0, 1}, {0.002, -0.003, 0.045}, Section2D::regular(6, 0.007, 0.2), 0.015, box),
             SectionFit::Kind::Regular},
            {"cross -y off-centre", pegOnBox({0, -1, 0}, {0.01, -0.05, 0.0}, cross(), 0.012, cube, {-0.01, 0.02}),
             SectionFit::Kind::NonConvex},
            {"U tilted", pegOnBox(tilted(), tilted() * 0.03, uShape(), 0.01, box), SectionFit::Kind::NonConvex},
            {"circle bare -z", pegOnBox({0, 0, -1}, {0.001, 0.002, -0.03}, Section2D::circle(0.006, 48), 0.06, bare),
             SectionFit::Kind::Circle},
            {"hexagon bare -x", pegOnBox({-1, 0, 0}, {-0.025, 0, 0.01}, Section2D::regular(6, 0.008, 0.0), 0.05, bare),
             SectionFit::Kind::Regular},
        };
    }

    /** verifyPeg rejects \a peg with a message holding each of \a parts. */
    void expectRejected(const TriangleMesh &mesh, const DeclaredPeg &peg, const std::vector<std::string> &parts)
    {
        try
        {
            verifyPeg(mesh, peg);
            ADD_FAILURE() << "accepted; expected: " << parts.front();
        }
        catch (const FeatureError &e)
        {
            std::printf("  rejected: %s\n", e.what());
            for (const auto &p : parts)
                EXPECT_THAT(e.what(), HasSubstr(p));
        }
    }

    DeclaredPeg moved(DeclaredPeg d, const Eigen::Vector3d &inFrame)
    {
        d.frame.translation() = d.frame * inFrame;
        return d;
    }

    /** The largest distance from the detected section's outline, seen in the mesh frame, to the generated one. */
    double outlineError(const DetectedPeg &p, const DeclaredPeg &truth)
    {
        double worst = 0.0;
        for (const auto &v : p.section.outline)
        {
            const Eigen::Vector3d local = truth.frame.inverse() * (p.frame * Eigen::Vector3d(v.x(), v.y(), 0.0));
            worst = std::max({worst, std::abs(local.z()), std::abs(truth.section.signedDistance(local.head<2>()))});
        }
        return worst;
    }
} // namespace

TEST(VerifyPeg, AcceptsEveryGeneratedPeg)
{
    for (const Case &c : cases())
    {
        SCOPED_TRACE(c.label);
        PegCheck check;
        ASSERT_NO_THROW(check = verifyPeg(c.part.mesh, c.part.peg));
        EXPECT_EQ(check.shoulder, c.part.shoulder);
    }
}

TEST(VerifyPeg, RejectsWrongSectionsLengthsTipsAndDirections)
{
    const Part cap = cases()[0].part; // circle d=20 mm, 20 mm long, +y, tip at (0, 60, 0) mm, on an 80 mm cube
    DeclaredPeg d = cap.peg;
    d.section = Section2D::circle(0.011, 64);
    expectRejected(cap.mesh, d,
                   {"peg 'spigot': at 0.006 mm behind the tip the section is narrower than declared",
                    "lies 1.000 mm outside the material"});
    d.section = Section2D::circle(0.009, 64);
    expectRejected(
        cap.mesh, d,
        {"peg 'spigot': at 0.005 mm behind the tip the material reaches 1.000 mm beyond the declared section"});
    d = cap.peg;
    d.length = 0.025; // beyond the base: the cube's face
    expectRejected(cap.mesh, d, {"at 20.005 mm behind the tip the material reaches", "beyond the declared section"});
    d.length = 0.015; // the section goes on
    expectRejected(cap.mesh, d,
                   {"the section goes on unchanged past the declared length 15.000 mm: the peg is 20.000 mm long"});
    // tips: 5 mm in (the peg goes on beyond it), 5 mm out (in the air), 3 mm aside
    d = moved(cap.peg, {0, 0, 0.005});
    d.length = 0.015;
    expectRejected(cap.mesh, d, {"the section goes on beyond the declared tip face: the tip is 5.000 mm further out"});
    expectRejected(cap.mesh, moved(cap.peg, {0, 0, -0.005}),
                   {"at 0.005 mm behind the tip there is no material on the peg's axis",
                    "(material there starts 5.000 mm behind the tip)"});
    expectRejected(cap.mesh, moved(cap.peg, {0.003, 0, 0}),
                   {"the material reaches 3.000 mm beyond the declared section"});
    // directions: reversed (into the part), sideways (+x at the tip)
    d = cap.peg;
    d.frame = frameFromAxis(Eigen::Vector3d::UnitY(), cap.peg.frame.translation());
    expectRejected(cap.mesh, d, {"at 0.005 mm behind the tip there is no material on the peg's axis"});
    d.frame = frameFromAxis(-Eigen::Vector3d::UnitX(), cap.peg.frame.translation());
    expectRejected(cap.mesh, d, {"peg 'spigot'"});
    // no peg: the middle of the cube's -x face
    d = cap.peg;
    d.frame = frameFromAxis(Eigen::Vector3d::UnitX(), Eigen::Vector3d(-0.04, 0, 0));
    expectRejected(cap.mesh, d, {"at 0.005 mm behind the tip the material reaches", "beyond the declared section"});
    // a bare prism declared too long: the body ends
    const Part bare = cases()[5].part;
    d = bare.peg;
    d.length = 0.07;
    expectRejected(bare.mesh, d, {"behind the tip there is no material on the peg's axis"});
}

TEST(VerifyPeg, EveryGeneratedPegRejectsItsWrongSizesAndLengths)
{
    for (const Case &c : cases())
    {
        SCOPED_TRACE(c.label);
        const DeclaredPeg &truth = c.part.peg;
        DeclaredPeg d = truth;
        for (double f : {1.1, 0.9})
        {
            std::vector<Eigen::Vector2d> v = truth.section.vertices;
            for (auto &p : v)
                p *= f;
            d.section = truth.section.kind == Section2D::Kind::Circle
                            ? Section2D::circle(f * truth.section.circumradius(), truth.section.sides)
                            : Section2D::polygon(v);
            // a scaled non-convex outline is not a superset of the true one (a U's gap grows too): either message
            const bool nonConvex = c.kind == SectionFit::Kind::NonConvex;
            expectRejected(c.part.mesh, d,
                           {nonConvex ? "behind the tip the"
                            : f > 1   ? "the section is narrower than declared"
                                      : "beyond the declared section"});
        }
        d = truth;
        d.length = truth.length + 0.005;
        expectRejected(c.part.mesh, d,
                       {c.part.shoulder ? "beyond the declared section" : "there is no material on the peg's axis"});
        d.length = 0.5 * truth.length;
        expectRejected(c.part.mesh, d, {"the section goes on unchanged past the declared length"});
    }
}

TEST(VerifyPeg, NonConvexSectionsMustMatch)
{
    const Part c = cases()[3].part; // the cross on -y
    DeclaredPeg d = c.peg;
    d.section = c.peg.section.rotated(M_PI / 8); // the arms turned: both wider and narrower than the mesh
    expectRejected(c.mesh, d, {"peg 'spigot': at 0.0", "beyond the declared section"});
    d.section = Section2D::rectangle(0.018, 0.018); // the cross's bounding square
    expectRejected(c.mesh, d, {"the section is narrower than declared"});
    const Part u = cases()[4].part; // the U, tilted
    d = u.peg;
    d.section = Section2D::rectangle(0.016, 0.012); // the U with its gap filled (centred on the U's centroid)
    expectRejected(u.mesh, d, {"at 0.005 mm behind the tip there is no material on the peg's axis"});
    d = moved(u.peg, {0.0, 0.001, 0.0}); // the U 1 mm aside
    expectRejected(u.mesh, d, {"the material reaches 1.000 mm beyond the declared section"});
}

TEST(DetectPegs, FindsEveryGeneratedPeg)
{
    for (const Case &c : cases())
    {
        SCOPED_TRACE(c.label);
        const std::vector<DetectedPeg> pegs = detectPegs(c.part.mesh);
        for (const auto &p : pegs)
            std::printf("%s: %s\n", c.label.c_str(), p.describe().c_str());
        ASSERT_EQ(pegs.size(), 1u);
        const DetectedPeg &p = pegs[0];
        const DeclaredPeg &truth = c.part.peg;
        EXPECT_EQ(p.name, "peg1");
        EXPECT_LT(angleDeg(p.direction(), -truth.frame.linear().col(2)), 1e-6);
        EXPECT_NEAR((p.frame.translation() - truth.frame.translation()).norm(), 0.0, 1e-8);
        EXPECT_EQ(p.section.kind, c.kind);
        EXPECT_NEAR(p.section.area, truth.section.area(), 1e-9);
        EXPECT_LT(outlineError(p, truth), 1e-8);
        EXPECT_NEAR(p.length, truth.length, 1e-9);
        EXPECT_EQ(p.shoulder, c.part.shoulder);
        // what was detected verifies as declared
        PegCheck check;
        ASSERT_NO_THROW(check = verifyPeg(c.part.mesh, p.declared()));
        EXPECT_EQ(check.shoulder, p.shoulder);
    }
}

TEST(DetectPegs, BarePrismIsAPegOfItselfAtItsMinusAxisEnd)
{
    // A prism pointing +y: both ends alike, the -y end is reported (as inferPeg leads with the -axis end).
    const Part p = pegOnBox({0, 1, 0}, {0, 0.03, 0}, Section2D::rectangle(0.01, 0.02), 0.05, {0, 0, 0});
    const std::vector<DetectedPeg> pegs = detectPegs(p.mesh);
    ASSERT_EQ(pegs.size(), 1u);
    EXPECT_LT(angleDeg(pegs[0].direction(), -Eigen::Vector3d::UnitY()), 1e-6);
    EXPECT_NEAR((pegs[0].frame.translation() - Eigen::Vector3d(0, -0.02, 0)).norm(), 0.0, 1e-9);
    EXPECT_FALSE(pegs[0].shoulder);
    // A pen (a cone on one end): its two ends differ, both are pegs; the cone is a lead-in of the +z one.
    const std::vector<DetectedPeg> pen = detectPegs(makeTippedPrism(Section2D::circle(0.005, 32), 0.14, 0.015));
    ASSERT_EQ(pen.size(), 2u);
    EXPECT_LT(angleDeg(pen[0].direction(), -Eigen::Vector3d::UnitZ()), 1e-6);
    EXPECT_LT(angleDeg(pen[1].direction(), Eigen::Vector3d::UnitZ()), 1e-6);
    for (const auto &p2 : pen)
    {
        EXPECT_NEAR(p2.length, 0.125, 1e-9);
        EXPECT_NO_THROW(verifyPeg(makeTippedPrism(Section2D::circle(0.005, 32), 0.14, 0.015), p2.declared()));
    }
    EXPECT_NEAR(pen[1].frame.translation().z(), 0.055, 1e-9) << "the tip face is where the cone starts";
    // A cube is a prism along each of its axes.
    EXPECT_EQ(detectPegs(makeBox({0.02, 0.02, 0.02})).size(), 3u);
}

TEST(DetectPegs, TwoPinPlugOfDifferentPins)
{
    // A 40 x 20 x 15 mm body with a d=4 mm circle pin and a hexagonal pin, both 10 mm long, on its -z face; the
    // hexagonal one 3 mm shorter, so that its tip is not at the end of the slice stack.
    const Eigen::Vector3d dir(0, 0, -1);
    Part a = pegOnBox(dir, {-0.01, 0, -0.01}, Section2D::circle(0.002, 32), 0.01, {0.04, 0.02, 0.015}, {-0.01, 0});
    const Part b = pegOnBox(dir, {0.01, 0, -0.007}, Section2D::regular(6, 0.0025, 0.0), 0.007, {0, 0, 0});
    a.mesh.append(b.mesh);
    const std::vector<DetectedPeg> pegs = detectPegs(a.mesh);
    for (const auto &p : pegs)
        std::printf("plug: %s\n", p.describe().c_str());
    ASSERT_EQ(pegs.size(), 2u);
    EXPECT_EQ(pegs[0].section.kind, SectionFit::Kind::Circle);
    EXPECT_NEAR(pegs[0].frame.translation().x(), -0.01, 1e-9);
    EXPECT_NEAR(pegs[0].length, 0.01, 1e-9);
    EXPECT_EQ(pegs[1].section.kind, SectionFit::Kind::Regular);
    EXPECT_EQ(pegs[1].section.sides, 6);
    EXPECT_NEAR((pegs[1].frame.translation() - Eigen::Vector3d(0.01, 0, -0.007)).norm(), 0.0, 1e-9);
    EXPECT_NEAR(pegs[1].length, 0.007, 1e-9);
    for (const auto &p : pegs)
    {
        EXPECT_TRUE(p.shoulder);
        EXPECT_LT(angleDeg(p.direction(), dir), 1e-6);
        EXPECT_NO_THROW(verifyPeg(a.mesh, p.declared()));
    }
}

TEST(DetectPegs, NothingOnASocket)
{
    for (bool through : {false, true})
        for (const Eigen::Vector2d at : {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.01, -0.015)})
        {
            const TriangleMesh socket = makeBlockWithHoles(
                {0.08, 0.08, 0.08}, {feature_test::cut("h", Section2D::circle(0.01, 64), at, 0.025, through)});
            EXPECT_TRUE(detectPegs(socket).empty()) << (through ? "through" : "blind") << " at " << at.transpose();
        }
}

TEST(DetectPegs, BoltShankShroudedPinAndChamferedTip)
{
    // A hex-head bolt (the issue's: head 13 mm across flats, shank d 7.8 mm, 20 mm long) pointing +z: the shank is
    // the peg, on the head as its shoulder; the head is not a peg (the shank behind it is narrower).
    const Eigen::Isometry3d f = frameFromAxis(-Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 0, 0.02));
    TriangleMesh bolt =
        makePrism(Section2D::circle(0.0039, 48), 0.02).transformed(f * Eigen::Translation3d(0, 0, 0.01));
    bolt.append(makePrism(Section2D::regular(6, 0.0065 / std::cos(M_PI / 6), 0.0), 0.005)
                    .transformed(f * Eigen::Translation3d(0, 0, 0.0225)));
    const std::vector<DetectedPeg> shank = detectPegs(bolt);
    ASSERT_EQ(shank.size(), 1u);
    std::printf("bolt: %s\n", shank[0].describe().c_str());
    EXPECT_EQ(shank[0].section.kind, SectionFit::Kind::Circle);
    EXPECT_NEAR(shank[0].section.radius, 0.0039, 1e-9);
    EXPECT_LT(angleDeg(shank[0].direction(), Eigen::Vector3d::UnitZ()), 1e-6);
    EXPECT_NEAR((shank[0].frame.translation() - f.translation()).norm(), 0.0, 1e-9);
    EXPECT_NEAR(shank[0].length, 0.02, 1e-9);
    EXPECT_TRUE(shank[0].shoulder);

    // A pin standing in a pocket (a connector's pin in its shroud): the shroud beside the tip leaves it free.
    TriangleMesh shroud = makeBlockWithHoles(
        {0.03, 0.03, 0.02}, {feature_test::cut("pocket", Section2D::circle(0.007, 48), {0, 0}, 0.012)});
    DeclaredPeg pin;
    pin.name = "pin";
    pin.frame = frameFromAxis(-Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 0, 0.006));
    pin.section = Section2D::circle(0.002, 32);
    pin.length = 0.008;
    shroud.append(makePrism(pin.section, pin.length).transformed(pin.frame * Eigen::Translation3d(0, 0, 0.004)));
    EXPECT_TRUE(verifyPeg(shroud, pin).shoulder);
    const std::vector<DetectedPeg> pins = detectPegs(shroud);
    ASSERT_EQ(pins.size(), 1u);
    EXPECT_NEAR((pins[0].frame.translation() - pin.frame.translation()).norm(), 0.0, 1e-9);
    EXPECT_NEAR(pins[0].length, pin.length, 1e-9);
    EXPECT_TRUE(pins[0].shoulder);

    // A peg with a conical lead-in (2 mm) pointing -x on a cube: the tip face is where the cone starts.
    DeclaredPeg tipped;
    tipped.name = "tipped";
    tipped.frame = frameFromAxis(Eigen::Vector3d::UnitX(), Eigen::Vector3d(-0.058, 0.0, 0.0));
    tipped.section = Section2D::circle(0.005, 48);
    tipped.length = 0.018;
    Eigen::Isometry3d flip = Eigen::Isometry3d::Identity();
    flip.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    TriangleMesh part = makeTippedPrism(tipped.section, 0.02, 0.002)
                            .transformed(tipped.frame * Eigen::Translation3d(0, 0, 0.008) * flip);
    part.append(makeBox({0.08, 0.08, 0.08}).transformed(tipped.frame * Eigen::Translation3d(0, 0, 0.018 + 0.04)));
    EXPECT_TRUE(verifyPeg(part, tipped).shoulder);
    const std::vector<DetectedPeg> lead = detectPegs(part);
    ASSERT_EQ(lead.size(), 1u);
    std::printf("tipped: %s\n", lead[0].describe().c_str());
    EXPECT_LT(angleDeg(lead[0].direction(), -Eigen::Vector3d::UnitX()), 1e-6);
    EXPECT_NEAR((lead[0].frame.translation() - tipped.frame.translation()).norm(), 0.0, 1e-9);
    EXPECT_NEAR(lead[0].length, 0.018, 1e-9);
    // declaring the tip at the cone's apex: the cone is not the section
    expectRejected(
        part, moved(tipped, {0, 0, -0.002}),
        {"at 0.003 mm behind the tip the section is narrower than declared: the declared outline lies 4.99"});
}

TEST(DetectPegs, TurnedPinWithAChamferedBaseInOneMesh)
{
    // A pin d=8 mm, 10 mm long, widening by a 1 mm chamfer into a d=24 mm collar: one closed mesh.
    const TriangleMesh m =
        lathe({{0, 0}, {0.004, 0}, {0.004, 0.01}, {0.005, 0.011}, {0.012, 0.011}, {0.012, 0.016}, {0, 0.016}}, 48);
    ASSERT_TRUE(m.isWatertight());
    const std::vector<DetectedPeg> pegs = detectPegs(m);
    for (const auto &p : pegs)
        std::printf("turned: %s\n", p.describe().c_str());
    ASSERT_EQ(pegs.size(), 1u);
    EXPECT_LT(angleDeg(pegs[0].direction(), -Eigen::Vector3d::UnitZ()), 1e-6);
    EXPECT_NEAR(pegs[0].frame.translation().norm(), 0.0, 1e-9);
    EXPECT_NEAR(pegs[0].length, 0.01, 1e-9);
    EXPECT_NEAR(pegs[0].section.radius, 0.004, 1e-9);
    EXPECT_TRUE(pegs[0].shoulder);
    EXPECT_TRUE(verifyPeg(m, pegs[0].declared()).shoulder) << "the chamfer widens beyond the section";
}

TEST(DetectPegs, TurnedPinWithAFineFilletAtItsBase)
{
    // A 1 mm fillet in 16 facets between the pin (d=8 mm, 10 mm) and the collar: its first facets widen the section
    // by less than the length tolerance, so the measured length may include them (up to 0.1 mm here).
    std::vector<Eigen::Vector2d> profile{{0, 0}, {0.004, 0}, {0.004, 0.01}};
    for (int i = 1; i <= 16; ++i)
    {
        const double th = M_PI - 0.5 * M_PI * i / 16; // centre (5, 10) mm, radius 1 mm, from (4, 10) to (5, 11)
        profile.emplace_back(0.005 + 0.001 * std::cos(th), 0.01 + 0.001 * std::sin(th));
    }
    profile.insert(profile.end(), {{0.012, 0.011}, {0.012, 0.016}, {0, 0.016}});
    const TriangleMesh m = lathe(profile, 48);
    const std::vector<DetectedPeg> pegs = detectPegs(m);
    for (const auto &p : pegs)
        std::printf("filleted: %s\n", p.describe().c_str());
    ASSERT_EQ(pegs.size(), 1u);
    EXPECT_NEAR(pegs[0].length, 0.01, 1e-4);
    EXPECT_TRUE(pegs[0].shoulder);
    EXPECT_TRUE(verifyPeg(m, pegs[0].declared()).shoulder);
    // Declared to where the fillet starts: the first facet is within the tolerance of the section, so the mesh says
    // the peg is longer, as detectPegs measures it.
    DeclaredPeg exact = pegs[0].declared();
    exact.length = 0.01;
    expectRejected(m, exact,
                   {"the section goes on unchanged past the declared length 10.000 mm: the peg is 10.098 mm long"});
}

TEST(ExternalPegs, FactoryAndAghPegsVerifyAsBarePrisms)
{
    // The Factory round peg: d=7.995 mm, 50 mm long (factory_asset_info_insertion.yaml), with a 0.5 mm chamfer at
    // each end: the constant section runs from z=0.5 to 49.5 mm.
    const TriangleMesh round =
        loadMeshFile(feature_test::sharedDir() + "/external/isaacgymenvs-factory/factory_round_peg_8mm_tight.obj");
    DeclaredPeg d;
    d.name = "factory";
    d.frame = frameFromAxis(Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 0, 0.0005));
    d.section = Section2D::circle(0.0079950 / 2, 64);
    d.length = 0.049;
    EXPECT_FALSE(verifyPeg(round, d).shoulder);
    DeclaredPeg wrong = d;
    wrong.section = Section2D::circle(0.0081 / 2, 64); // the hole's diameter
    expectRejected(round, wrong, {"the section is narrower than declared"});
    const std::vector<DetectedPeg> found = detectPegs(round);
    ASSERT_EQ(found.size(), 1u);
    std::printf("factory: %s\n", found[0].describe().c_str());
    EXPECT_EQ(found[0].section.kind, SectionFit::Kind::Circle);
    EXPECT_NEAR(2.0 * found[0].section.radius, 0.007995, 2e-5);
    EXPECT_NEAR(found[0].length, 0.049, 1e-6);
    EXPECT_NEAR((found[0].frame.translation() - d.frame.translation()).norm(), 0.0, 1e-5);
    // The AGH square peg: 100 mm long, a bare prism.
    const TriangleMesh agh =
        loadMeshFile(feature_test::sharedDir() + "/external/agh-ceai-scene_props/pegs/4gon_peg.stl", 0.001);
    const std::vector<DetectedPeg> square = detectPegs(agh);
    ASSERT_EQ(square.size(), 1u);
    std::printf("agh: %s\n", square[0].describe().c_str());
    EXPECT_EQ(square[0].section.sides, 4);
    EXPECT_NEAR(square[0].length, 0.1, 1e-4);
    EXPECT_FALSE(verifyPeg(agh, square[0].declared()).shoulder);
}

TEST(ExternalPegs, NoPegOnTheExternalSockets)
{
    // An open mesh with split faces (Factory) and a board with four holes (AGH): no protrusion anywhere.
    const std::string ext = feature_test::sharedDir() + "/external/";
    for (const auto &f : {std::make_pair(ext + "isaacgymenvs-factory/factory_round_hole_8mm_subdiv_3x.obj", 1.0),
                          std::make_pair(ext + "isaacgymenvs-factory/factory_rectangular_hole_8mm_subdiv_3x.obj", 1.0),
                          std::make_pair(ext + "agh-ceai-scene_props/holes/insertion_box_t5mm.stl", 0.001)})
    {
        const std::vector<DetectedPeg> pegs = detectPegs(loadMeshFile(f.first, f.second));
        for (const auto &p : pegs)
            std::printf("%s: %s\n", f.first.c_str(), p.describe().c_str());
        EXPECT_TRUE(pegs.empty()) << f.first;
    }
}
