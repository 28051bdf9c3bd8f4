// The shipped knowledge (all.yaml) over hand-written base facts: the pen / penbox use case and
// the 4-hole shape sorter of the paper (section 4), as the environment layer would emit them.
#include <gtest/gtest.h>

#include <algorithm>

#include "ompl_semantic/ontology_rules/KnowledgeBase.h"

using namespace ompl_semantic::datalog;

namespace
{
    Value S(const std::string &s)
    {
        return Value::symbol(s);
    }
    Value V(double x, double y, double z)
    {
        return Value::vec3(x, y, z);
    }
    Value N(double x)
    {
        return Value::number(x);
    }

    std::string dump(const KnowledgeBase &kb)
    {
        std::string s;
        for (const auto &d : kb.diagnostics())
            s += d.str() + "\n";
        return s;
    }

    std::vector<std::string> column(const std::vector<Answer> &as, std::size_t k = 0)
    {
        std::vector<std::string> out;
        for (const auto &a : as)
            out.push_back(a.at(k).second.str());
        return out;
    }

    void body(KnowledgeBase &kb, const std::string &b, const std::string &cls, const std::string &shape, bool movable)
    {
        const std::string src = "scene:" + b;
        kb.addFact("instance_of", {S(b), S("RigidBody")}, src);
        kb.addFact("instance_of", {S(b), S(cls)}, src);
        kb.addFact("has_shape", {S(b), S(shape)}, src);
        kb.addFact("has_mobility", {S(b), S(movable ? "movable" : "fixed")}, src);
    }

    void hole(KnowledgeBase &kb, const std::string &p, const std::string &b, const std::string &shape, Value opening,
              const Value *symmetric)
    {
        const std::string src = "scene:" + p;
        kb.addFact("instance_of", {S(p), S("Place")}, src);
        kb.addFact("instance_of", {S(p), S("Hole")}, src);
        kb.addFact("hole_of", {S(p), S(b)}, src);
        kb.addFact("has_space_in_container", {S(b), S(p)}, src);
        kb.addFact("has_shape", {S(p), S(shape)}, src);
        kb.addFact("has_central_axis", {S(p), opening}, src);
        kb.addFact("has_opening_direction", {S(p), opening}, src);
        kb.addFact("has_origin", {S(p), V(0, 0, 0)}, src);
        if (symmetric)
            kb.addFact("has_symmetric_vector", {S(p), *symmetric}, src);
    }

    void action(KnowledgeBase &kb, const std::string &a, const std::string &o, const std::string &ref, const std::string &rel)
    {
        const std::string src = "experiment:" + a;
        kb.addFact("instance_of", {S(a), S("PrimitiveAction")}, src);
        kb.addFact("action_identity", {S(a), S("insert")}, src);
        kb.addFact("manipulated_object", {S(a), S(o)}, src);
        kb.addFact("reference_geometry", {S(a), S(ref)}, src);
        kb.addFact("spatial_constraint", {S(a), S(rel), S(o), S(ref)}, src);
    }

    KnowledgeBase shipped()
    {
        KnowledgeBase kb;
        kb.loadFile(shippedKnowledgeDir() + "/all.yaml");
        EXPECT_FALSE(kb.hasErrors()) << dump(kb);
        return kb;
    }

    /** The paper's shape sorter: O1 (fixed) with holes P2 cylinder, P3 cuboid, P4 pentagonal prism,
        P5 triangular prism; O2..O5 movable; plus O9, a cuboid too large for P3. */
    void shapeSorter(KnowledgeBase &kb, bool withBadObject)
    {
        kb.addFact("instance_of", {S("p1"), S("Place")}, "scene:p1");
        kb.addFact("default_place", {S("p1")}, "scene:p1");
        body(kb, "o1", "ShapeSorter", "mesh", false);
        const Value up = V(0, 0, 1), x = V(1, 0, 0), y = V(0, 1, 0);
        hole(kb, "p2", "o1", "cylinder", up, nullptr);
        hole(kb, "p3", "o1", "cuboid", up, &x);
        hole(kb, "p4", "o1", "pentagonal_prism", up, &y);
        hole(kb, "p5", "o1", "triangular_prism", up, &x);
        const char *shapes[] = {"cylinder", "triangular_prism", "cuboid", "pentagonal_prism"};
        for (int i = 0; i < 4; ++i)
        {
            std::string o = "o" + std::to_string(i + 2);
            body(kb, o, "Block", shapes[i], true);
            kb.addFact("has_pointing_direction", {S(o), V(0, -1, 0)}, "scene:" + o);
            if (i != 0)  // a cylinder has no symmetric vector: its rotation about the axis stays free
                kb.addFact("has_symmetric_vector", {S(o), V(0, 0, 1)}, "scene:" + o);
            action(kb, "a" + std::to_string(i + 2), o, "o1", "shape_aligned");
        }
        kb.addFact("radial_clearance", {S("o2"), S("p2"), N(0.002)});
        kb.addFact("radial_clearance", {S("o3"), S("p5"), N(0.003)});
        kb.addFact("radial_clearance", {S("o4"), S("p3"), N(0.004)});
        kb.addFact("radial_clearance", {S("o5"), S("p4"), N(0.01)});
        for (const char *o : {"o2", "o3", "o4", "o5"})
            kb.addFact("section_width", {S(o), N(0.03)});
        if (withBadObject)
        {
            body(kb, "o9", "Block", "cuboid", true);
            kb.addFact("has_pointing_direction", {S("o9"), V(0, -1, 0)}, "scene:o9");
            kb.addFact("radial_clearance", {S("o9"), S("p3"), N(-0.002)});
            action(kb, "a9", "o9", "o1", "shape_aligned");
        }
    }
}  // namespace

TEST(ShippedKnowledge, LoadsWithoutDiagnostics)
{
    KnowledgeBase kb = shipped();
    kb.evaluate();
    EXPECT_TRUE(kb.diagnostics().empty()) << dump(kb);
}

TEST(ShippedKnowledge, PenIntoPenbox)
{
    KnowledgeBase kb = shipped();
    kb.addFact("instance_of", {S("p1"), S("Place")}, "scene:p1");
    kb.addFact("default_place", {S("p1")}, "scene:p1");
    body(kb, "pen1", "Pen", "cylinder", true);
    kb.addFact("has_pointing_direction", {S("pen1"), V(1, 0, 0)}, "scene:pen1");
    kb.addFact("has_colour", {S("pen1"), S("blue")}, "scene:pen1");
    body(kb, "penbox1", "Penbox", "cuboid", false);
    kb.addFact("has_function", {S("penbox1"), S("storing_pens")}, "scene:penbox1");
    hole(kb, "p2", "penbox1", "cylinder", V(0, 0, 1), nullptr);
    kb.addFact("instance_of", {S("bd1"), S("Border")}, "scene:bd1");
    kb.addFact("instance_of", {S("bd1"), S("Opening")}, "scene:bd1");
    kb.addFact("connects", {S("bd1"), S("p1"), S("p2")}, "scene:bd1");
    kb.addFact("has_opening_direction", {S("bd1"), V(0, 0, 1)}, "scene:bd1");
    kb.addFact("has_center", {S("bd1"), V(0, 0, 0.1)}, "scene:bd1");
    kb.addFact("has_opening", {S("penbox1"), S("bd1")}, "scene:bd1");
    kb.addFact("radial_clearance", {S("pen1"), S("p2"), N(0.0015)}, "scene:clearance");
    kb.addFact("section_width", {S("pen1"), N(0.02)}, "scene:pen1");
    action(kb, "insert_pen", "pen1", "penbox1", "point_to");
    kb.evaluate();
    EXPECT_TRUE(kb.diagnostics().empty()) << dump(kb);

    EXPECT_EQ(column(kb.query("goal_place(insert_pen, ?p)")), std::vector<std::string>{"p2"});
    auto ag = kb.query("against(insert_pen, ?e, ?v)");
    ASSERT_EQ(ag.size(), 1u);
    EXPECT_EQ(ag[0][0].second.str(), "pointing_direction");
    EXPECT_EQ(ag[0][1].second.str(), "[0, 0, 1]");
    EXPECT_TRUE(kb.query("same_direction(insert_pen, ?e, ?v)").empty());
    EXPECT_EQ(column(kb.query("complexity(p2, ?c)")), std::vector<std::string>{"narrow"});
    EXPECT_EQ(column(kb.query("complexity(p1, ?c)")), std::vector<std::string>{"free"});
    EXPECT_EQ(column(kb.query("adjacent(p2, ?q)")), std::vector<std::string>{"p1"});

    // Fig. 10: the container place of Penbox1
    const NamedQuery *fig10 = nullptr;
    for (const auto &q : kb.queries())
        if (q.id == "fig10_container_place_of_penbox")
            fig10 = &q;
    ASSERT_NE(fig10, nullptr);
    auto res = kb.query(fig10->text);
    ASSERT_EQ(res.size(), 1u);
    EXPECT_EQ(res[0][0].first, "reference_geometry");
    EXPECT_EQ(res[0][0].second.str(), "penbox1");
    EXPECT_EQ(res[0][1].first, "container_place");
    EXPECT_EQ(res[0][1].second.str(), "p2");

    std::string why = kb.why("goal_place(insert_pen, p2)");
    EXPECT_NE(why.find("[rule goal_place_hole at "), std::string::npos) << why;
    EXPECT_NE(why.find("radial_clearance(pen1, p2, 0.0015)  [fact from scene:clearance]"), std::string::npos) << why;
    EXPECT_NE(why.find("| 0.0015 > 0"), std::string::npos) << why;
}

TEST(ShippedKnowledge, ShapeSorterGoalsAndConstraints)
{
    KnowledgeBase kb = shipped();
    shapeSorter(kb, false);
    kb.evaluate();
    EXPECT_TRUE(kb.diagnostics().empty()) << dump(kb);

    const std::pair<const char *, const char *> goals[] = {{"a2", "p2"}, {"a3", "p5"}, {"a4", "p3"}, {"a5", "p4"}};
    for (const auto &g : goals)
    {
        SCOPED_TRACE(g.first);
        EXPECT_EQ(column(kb.query(std::string("goal_place(") + g.first + ", ?p)")), std::vector<std::string>{g.second});
        auto ag = kb.query(std::string("against(") + g.first + ", ?e, ?v)");
        ASSERT_EQ(ag.size(), 1u);
        EXPECT_EQ(ag[0][0].second.str(), "pointing_direction");
        EXPECT_EQ(ag[0][1].second.str(), "[0, 0, 1]");
        EXPECT_EQ(column(kb.query(std::string("object_element(") + g.first + ", pointing_direction, ?u)")),
                  std::vector<std::string>{"[0, -1, 0]"});
    }
    // same_direction on the symmetric vectors, except for the cylinder (o2 has no symmetric vector)
    EXPECT_TRUE(kb.query("same_direction(a2, ?e, ?v)").empty());
    const std::pair<const char *, const char *> sym[] = {{"a3", "[1, 0, 0]"}, {"a4", "[1, 0, 0]"}, {"a5", "[0, 1, 0]"}};
    for (const auto &s : sym)
    {
        SCOPED_TRACE(s.first);
        auto sd = kb.query(std::string("same_direction(") + s.first + ", ?e, ?v)");
        ASSERT_EQ(sd.size(), 1u);
        EXPECT_EQ(sd[0][0].second.str(), "symmetric_vector");
        EXPECT_EQ(sd[0][1].second.str(), s.second);
    }
    // the general form carries both
    EXPECT_EQ(kb.query("geometric_constraint(a3, ?r, ?e, ?v)").size(), 2u);
    // complexity: below 15 % of the 30 mm width is narrow (2, 3 and 4 mm); p4 (10 mm, 33 %) and the default place are free
    EXPECT_EQ(column(kb.query("complexity(?p, narrow)")), (std::vector<std::string>{"p2", "p3", "p5"}));
    EXPECT_EQ(column(kb.query("complexity(?p, free)")), (std::vector<std::string>{"p1", "p4"}));
    EXPECT_EQ(column(kb.query("instance_of(?c, Container)")), std::vector<std::string>{"o1"});
}

TEST(ShippedKnowledge, AnnotatedComplexityWins)
{
    KnowledgeBase kb = shipped();
    shapeSorter(kb, false);
    kb.addFact("annotated_complexity", {S("p2"), S("free")}, "scene:p2");
    kb.addFact("annotated_complexity", {S("p4"), S("narrow")}, "scene:p4");
    kb.evaluate();
    EXPECT_TRUE(kb.diagnostics().empty()) << dump(kb);
    EXPECT_EQ(column(kb.query("complexity(?p, narrow)")), (std::vector<std::string>{"p3", "p4", "p5"}));
    EXPECT_EQ(column(kb.query("complexity(?p, free)")), (std::vector<std::string>{"p1", "p2"}));
}

TEST(ShippedKnowledge, NoFittingHoleIsAnError)
{
    KnowledgeBase kb = shipped();
    shapeSorter(kb, true);
    kb.evaluate();
    ASSERT_TRUE(kb.hasErrors());
    std::vector<std::string> errors, warnings;
    for (const auto &d : kb.diagnostics())
        (d.severity == Diagnostic::Severity::Error ? errors : warnings).push_back(d.str());
    ASSERT_EQ(errors.size(), 1u) << dump(kb);
    EXPECT_NE(errors[0].find("mapping.yaml:"), std::string::npos) << errors[0];
    EXPECT_NE(errors[0].find("error: insert o9 into o1: no hole of o1 fits o9 (tried p2, p3, p4, p5) "
                             "[insert_without_goal_place]"),
              std::string::npos)
        << errors[0];
    // and one warning per rejected hole says why
    std::string all = dump(kb);
    EXPECT_NE(all.find("insert o9: hole p3 of o1 rejected (too_small)"), std::string::npos) << all;
    EXPECT_NE(all.find("insert o9: hole p2 of o1 rejected (shape_mismatch)"), std::string::npos) << all;
    EXPECT_TRUE(kb.query("goal_place(a9, ?p)").empty());
    // the other actions are unaffected
    EXPECT_EQ(column(kb.query("goal_place(a4, ?p)")), std::vector<std::string>{"p3"});
}

TEST(ShippedKnowledge, ReferenceGeometryIsAPlace)
{
    KnowledgeBase kb = shipped();
    shapeSorter(kb, false);
    action(kb, "a6", "o3", "p5", "shape_aligned");
    kb.addFact("action_identity", {S("a7"), S("put")}, "experiment:a7");
    kb.addFact("instance_of", {S("a7"), S("PrimitiveAction")}, "experiment:a7");
    kb.addFact("manipulated_object", {S("a7"), S("o2")}, "experiment:a7");
    kb.addFact("reference_geometry", {S("a7"), S("p1")}, "experiment:a7");
    kb.evaluate();
    // The put's place is its goal place, but a put needs a box place (a floor, a footprint): the rules say so.
    ASSERT_EQ(kb.diagnostics().size(), 1u) << dump(kb);
    EXPECT_NE(kb.diagnostics().front().str().find("put o2 into p1: p1 is not a box place"), std::string::npos) << dump(kb);
    EXPECT_EQ(column(kb.query("goal_place(a6, ?p)")), std::vector<std::string>{"p5"});
    EXPECT_EQ(kb.query("geometric_constraint(a6, ?r, ?e, ?v)").size(), 2u);
    EXPECT_EQ(column(kb.query("goal_place(a7, ?p)")), std::vector<std::string>{"p1"});
}

TEST(ShippedKnowledge, CardinalityOfHoleAxis)
{
    KnowledgeBase kb = shipped();
    shapeSorter(kb, false);
    kb.addFact("has_central_axis", {S("p3"), V(1, 0, 0)}, "scene:p3");
    kb.evaluate();
    std::string all = dump(kb);
    EXPECT_NE(all.find("error: cardinality: p3 is a Hole and has 2 has_central_axis values ([0, 0, 1], [1, 0, 0]); "
                       "Hole requires exactly 1 [class:Hole.has_central_axis]"),
              std::string::npos)
        << all;
}

TEST(ShippedKnowledge, MissingPointingDirectionIsAWarning)
{
    KnowledgeBase kb = shipped();
    shapeSorter(kb, false);
    body(kb, "o6", "Block", "cuboid", true);
    kb.addFact("radial_clearance", {S("o6"), S("p3"), N(0.003)});
    action(kb, "a6", "o6", "o1", "shape_aligned");
    kb.evaluate();
    EXPECT_FALSE(kb.hasErrors()) << dump(kb);
    ASSERT_EQ(kb.diagnostics().size(), 1u) << dump(kb);
    EXPECT_NE(kb.diagnostics()[0].str().find("warning: action a6: shape_aligned constrains o6, which has no pointing "
                                             "direction; no Against constraint is derived"),
              std::string::npos)
        << dump(kb);
    EXPECT_EQ(column(kb.query("goal_place(a6, ?p)")), std::vector<std::string>{"p3"});
    EXPECT_TRUE(kb.query("against(a6, ?e, ?v)").empty());
}
