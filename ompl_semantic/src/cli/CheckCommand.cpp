// ompl-semantic check SCENE.yaml [--json]: loads a scene, builds every layer and prints them.
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "Commands.h"
#include "ompl_semantic/environment/Occupancy.h"
#include "ompl_semantic/environment/Environment.h"
#include "ompl_semantic/query/QueryConstructor.h"

namespace ompl_semantic::cli
{
    namespace
    {
        std::string scenePath;
        bool asJson = false;

        nlohmann::json vec(const Eigen::Vector3d &v)
        {
            return {v.x(), v.y(), v.z()};
        }

        std::string fmt(const Eigen::Vector3d &v, int precision = 4)
        {
            std::ostringstream s;
            s << std::fixed << std::setprecision(precision) << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
            return s.str();
        }

        const char *kindName(Place::Kind k)
        {
            switch (k)
            {
                case Place::Kind::Default:
                    return "default";
                case Place::Kind::Box:
                    return "box";
                case Place::Kind::Cylinder:
                    return "cylinder";
                case Place::Kind::Prism:
                    return "prism";
                case Place::Kind::Hole:
                    return "hole";
            }
            return "?";
        }

        /** The complexity of each place: as annotated in the scene, else as the rules conclude, else unknown. */
        class PlaceComplexity
        {
        public:
            explicit PlaceComplexity(const Environment &env)
            {
                const datalog::KnowledgeBase kb = buildKnowledge(env, {});
                for (const auto &a : kb.query("complexity(?p, ?c)"))
                    inferred_[a[0].second.str()] = a[1].second.str();
            }

            /** "narrow (annotated)", "free (inferred)" or "unknown (no rule concludes)". */
            std::string describe(const Place &p) const
            {
                if (p.complexity)
                    return *p.complexity + " (annotated)";
                auto it = inferred_.find(p.name);
                return it == inferred_.end() ? std::string("unknown (no rule concludes)") : it->second + " (inferred)";
            }
            std::string value(const Place &p) const
            {
                return p.complexity ? *p.complexity : inferred_.count(p.name) ? inferred_.at(p.name) : "unknown";
            }
            const char *source(const Place &p) const
            {
                return p.complexity ? "annotated" : inferred_.count(p.name) ? "inferred" : "none";
            }

        private:
            std::map<std::string, std::string> inferred_;
        };

        nlohmann::json bodyJson(const RigidBody &b)
        {
            nlohmann::json jb = {{"name", b.name},
                                 {"class", b.className},
                                 {"geometry", b.geometryType},
                                 {"shape", b.shape},
                                 {"mobility", b.movable ? "movable" : "fixed"},
                                 {"triangles", b.mesh.triangles.size()},
                                 {"vertices", b.mesh.vertices.size()},
                                 {"volume", b.mesh.volume()},
                                 {"watertight", b.mesh.isWatertight()},
                                 {"position", vec(b.pose.translation())}};
            if (!b.colour.empty())
                jb["colour"] = b.colour;
            if (!b.function.empty())
                jb["function"] = b.function;
            if (!b.meshFile.empty())
                jb["file"] = b.meshFile;
            if (b.geometryType != "block" && !b.holes.empty())
            {
                jb["holes"] = nlohmann::json::array();
                for (const auto &h : b.holes)
                    jb["holes"].push_back({{"name", h.cut.name},
                                           {"detected", h.detected},
                                           {"opening", vec(h.frame.translation())},
                                           {"opening_direction", vec(h.frame.linear().col(2))},
                                           {"section", h.cut.section.shapeName()},
                                           {"circumradius", h.cut.section.circumradius()},
                                           {"min_width", h.cut.section.minWidth()},
                                           {"through", h.cut.through},
                                           {"depth", h.top - h.floor},
                                           {"summary", h.summary}});
            }
            for (const auto &g : b.pegs)
                jb["pegs"].push_back({{"name", g.name},
                                      {"tip", vec(g.tip)},
                                      {"direction", vec(g.direction)},
                                      {"section", g.section.shapeName()},
                                      {"circumradius", g.section.circumradius()},
                                      {"min_width", g.section.minWidth()},
                                      {"length", g.length},
                                      {"shoulder", g.shoulder},
                                      {"summary", g.summary}});
            if (!b.featureNotes.empty())
                jb["features"] = b.featureNotes;
            return jb;
        }

        /** Place \a i of the scene with its free cells. */
        nlohmann::json placeJson(const Place &p, int i, const FreeSpace &fs, const PlaceComplexity &complexity)
        {
            nlohmann::json jp = {{"name", p.name},
                                 {"kind", kindName(p.kind)},
                                 {"cells", fs.placeCells(i).size()},
                                 {"volume", fs.placeVolume(i)},
                                 {"complexity", complexity.value(p)},
                                 {"complexity_source", complexity.source(p)}};
            if (p.congestion)
                jp["congestion"] = *p.congestion;
            if (!p.shape.empty())
                jp["shape"] = p.shape;
            if (p.kind != Place::Kind::Hole)
                return jp;
            jp["body"] = p.body;
            if (p.onto)
                jp["shaft"] = true;  // the space around shaft `body` (docs/onto.md), not a hole of it
            jp["hole"] = p.hole;
            jp["region_volume"] = p.regionVolume();
            jp["opening_direction"] = vec(p.openingDirection());
            if (p.section)
                jp["section"] = {{"kind", p.section->convex ? "convex" : "non_convex"},
                                 {"vertices", p.section->vertices.size()},
                                 {"symmetry_order", p.section->symmetryOrder()},
                                 {"min_width", p.section->minWidth()},
                                 {"circumradius", p.section->circumradius()}};
            return jp;
        }

        /** The topological layer: "borders" and the "graph" of their arcs. */
        void topologyJson(const Scene &scene, const FreeSpace &fs, nlohmann::json &j)
        {
            j["borders"] = nlohmann::json::array();
            for (const auto &b : fs.borders())
                j["borders"].push_back({{"name", b.name},
                                        {"places", {scene.places[b.placeA].name, scene.places[b.placeB].name}},
                                        {"center", vec(b.center)},
                                        {"direction", vec(b.normal)},
                                        {"extent", b.extent},
                                        {"opening", b.opening}});
            j["graph"] = nlohmann::json::array();
            for (const auto &e : fs.edges())
                j["graph"].push_back({{"from", fs.borders()[e.from].name},
                                      {"to", fs.borders()[e.to].name},
                                      {"place", scene.places[e.place].name},
                                      {"distance", e.distance}});
        }

        nlohmann::json clearancesJson(const Environment &env)
        {
            nlohmann::json list = nlohmann::json::array();
            for (const auto &c : env.clearances())
                if (c.sameShape)
                    list.push_back({{"body", c.body},
                                    {"place", c.place},
                                    {"section", c.section},
                                    {"measured", c.measured},
                                    {"width", c.width},
                                    {"relative", c.relative()},
                                    {"fits", c.section > 0.0}});
            return list;
        }

        /** `check --json`: every layer in one object. */
        nlohmann::json checkJson(const Environment &env, const PlaceComplexity &complexity)
        {
            const Scene &scene = env.scene();
            const FreeSpace &fs = env.freeSpace();
            nlohmann::json j;
            j["scene"] = scene.name;
            j["file"] = scene.file;
            j["workspace"] = {{"min", vec(scene.workspace.min())}, {"max", vec(scene.workspace.max())}};
            j["bodies"] = nlohmann::json::array();
            for (const auto &b : scene.bodies)
                j["bodies"].push_back(bodyJson(b));
            j["places"] = nlohmann::json::array();
            for (std::size_t i = 0; i < scene.places.size(); ++i)
                j["places"].push_back(placeJson(scene.places[i], static_cast<int>(i), fs, complexity));
            topologyJson(scene, fs, j);
            j["cells"] = {{"free", fs.count(Cell::State::Free)},
                          {"occupied", fs.count(Cell::State::Occupied)},
                          {"mixed", fs.count(Cell::State::Mixed)},
                          {"max_depth", fs.maxDepth()}};
            j["clearances"] = clearancesJson(env);
            j["occupied_holes"] = nlohmann::json::array();
            for (const auto &o : holeOccupants(scene))
                j["occupied_holes"].push_back({{"place", o.place}, {"body", o.body}});
            const auto minC = env.minClearance();
            j["min_clearance"] = minC ? nlohmann::json(*minC) : nlohmann::json(nullptr);
            j["motion_resolution"] = env.motionResolution();
            return j;
        }

        /** The rigid bodies, then the holes and features found in their meshes. */
        void printBodies(const Scene &scene)
        {
            std::cout << "bodies (" << scene.bodies.size() << ")\n";
            for (const auto &b : scene.bodies)
                std::printf("  %-10s %-12s %-16s %-8s %6zu triangles  volume %.3e m^3%s\n", b.name.c_str(),
                            b.className.c_str(), b.shape.c_str(), b.movable ? "movable" : "fixed", b.mesh.triangles.size(),
                            b.mesh.volume(), b.mesh.isWatertight() ? "" : "  (not watertight)");
            for (const auto &b : scene.bodies)
            {
                if (b.geometryType != "block")
                    for (const auto &h : b.holes)
                        std::printf("  %s hole %s\n", b.name.c_str(), h.summary.c_str());
                for (const auto &g : b.pegs)
                    std::printf("  %s peg %s\n", b.name.c_str(), g.summary.c_str());
                for (const auto &n : b.featureNotes)
                    std::printf("  %s %s\n", b.name.c_str(), n.c_str());
            }
        }

        void printPlaces(const Scene &scene, const FreeSpace &fs, const PlaceComplexity &complexity)
        {
            std::cout << "\nplaces (" << scene.places.size() << ")\n";
            for (std::size_t i = 0; i < scene.places.size(); ++i)
            {
                const Place &p = scene.places[i];
                std::string where = p.onto                          ? "around shaft " + p.body
                                    : p.kind == Place::Kind::Hole ? "hole " + p.hole + " of " + p.body
                                                                  : kindName(p.kind);
                std::printf("  %-6s %-26s %6zu cells  %.3e m^3  complexity %s%s%s\n", p.name.c_str(), where.c_str(),
                            fs.placeCells(static_cast<int>(i)).size(), fs.placeVolume(static_cast<int>(i)),
                            complexity.describe(p).c_str(), p.shape.empty() ? "" : "  shape ", p.shape.c_str());
                // A non-convex section says what it is: the shape name alone (polygon_prism) does not.
                if (p.kind == Place::Kind::Hole && p.section && !p.section->convex)
                    std::printf("         section non-convex polygon, %zu vertices, symmetry order %d, width %.4f mm, "
                                "circumradius %.4f mm\n",
                                p.section->vertices.size(), p.section->symmetryOrder(), 1e3 * p.section->minWidth(),
                                1e3 * p.section->circumradius());
            }
            // Any body in a hole, fixed or movable, occupies it (Occupancy.h): the rules reject such a hole.
            for (const auto &o : holeOccupants(scene))
                std::printf("  %s is occupied by %s\n", o.place.c_str(), o.body.c_str());
        }

        /** The borders and the topological graph's arcs. */
        void printTopology(const Scene &scene, const FreeSpace &fs)
        {
            std::cout << "\nborders (" << fs.borders().size() << ")\n";
            for (const auto &b : fs.borders())
                std::printf("  %-12s %s | %s  centre %s  direction %s  extent %.4f m\n", b.name.c_str(),
                            scene.places[b.placeA].name.c_str(), scene.places[b.placeB].name.c_str(), fmt(b.center).c_str(),
                            fmt(b.normal, 3).c_str(), b.extent);
            std::cout << "\ntopological graph: " << fs.borders().size() << " border nodes, " << fs.edges().size() << " place arcs\n";
            for (const auto &e : fs.edges())
                std::printf("  %s -- %s via %s  %.4f m\n", fs.borders()[e.from].name.c_str(), fs.borders()[e.to].name.c_str(),
                            scene.places[e.place].name.c_str(), e.distance);
        }

        /** Each movable body in each hole of its shape, then the smallest clearance and the motion resolution. */
        void printClearances(const Environment &env)
        {
            std::cout << "\nclearances (movable body in a hole of the same shape)\n";
            for (const auto &c : env.clearances())
                if (c.sameShape)
                {
                    // Only a section that fits has an inserted pose to measure (Clearance::measured is -1 otherwise).
                    char measured[64] = "not measured (no inserted pose)";
                    if (c.measured >= 0.0)
                        std::snprintf(measured, sizeof measured, "%.4f mm", c.measured * 1e3);
                    std::printf("  %-8s in %-6s radial %.4f mm (%.2f %% of width %.2f mm), FCL distance at the inserted pose %s%s\n",
                                c.body.c_str(), c.place.c_str(), c.section * 1e3, 100.0 * c.relative(), c.width * 1e3,
                                measured, c.section > 0 ? "" : "  DOES NOT FIT");
                }
            if (const auto minC = env.minClearance())
                std::printf("minimum clearance %.4f mm; motion resolution %.4f mm\n", *minC * 1e3, env.motionResolution() * 1e3);
            else
                std::printf("no movable body has a matching hole; motion resolution %.4f mm\n", env.motionResolution() * 1e3);
        }

        /** `check` as text: each layer of the model in turn. */
        void printCheck(const Environment &env, const PlaceComplexity &complexity)
        {
            const Scene &scene = env.scene();
            const FreeSpace &fs = env.freeSpace();
            std::cout << "scene " << scene.name << " (" << scene.file << ")\n";
            std::cout << "workspace " << fmt(scene.workspace.min()) << " .. " << fmt(scene.workspace.max()) << " m\n\n";
            printBodies(scene);
            std::cout << "\nfree space: octree to depth " << fs.maxDepth() << ": " << fs.count(Cell::State::Free) << " free, "
                      << fs.count(Cell::State::Occupied) << " occupied, " << fs.count(Cell::State::Mixed) << " mixed cells\n";
            printPlaces(scene, fs, complexity);
            printTopology(scene, fs);
            printClearances(env);
        }
    }  // namespace

    void addCheckCommand(CLI::App &app)
    {
        CLI::App *cmd = app.add_subcommand("check", "Load a scene, build every layer of the environment model, print them");
        cmd->add_option("scene", scenePath, "scene file (YAML)")->required();
        cmd->add_flag("--json", asJson, "print one JSON object instead of text");
    }

    int runCheck()
    {
        const auto env = Environment::load(scenePath);
        const PlaceComplexity complexity(*env);
        if (asJson)
            std::cout << checkJson(*env, complexity).dump(2) << "\n";
        else
            printCheck(*env, complexity);
        return 0;
    }
}  // namespace ompl_semantic::cli
