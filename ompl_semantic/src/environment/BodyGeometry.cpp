// The geometric layer of a body (`geometry:`): parametric solids, blocks with prismatic holes, mesh files.
#include <filesystem>
#include <set>
#include <sstream>

#include "SceneReading.h"

namespace ompl_semantic::detail
{
    namespace
    {
        const std::vector<std::string> kGeometryTypes = {"box",   "cylinder", "tipped_cylinder", "prism",
                                                         "polygon_prism", "block", "mesh"};

        void readBox(MapReader &r, RigidBody &b)
        {
            const Eigen::Vector3d s = readSize(r);
            b.mesh = makeBox(s);
            b.section = Section2D::rectangle(s.x(), s.y());
            b.length = s.z();
        }

        /** A cylinder, or a tipped one (a cone of `tip_length` at its +z end, as a pen's). */
        void readCylinder(MapReader &r, RigidBody &b)
        {
            const double radius = feature(r, "radius");
            b.length = feature(r, "length");
            b.section = Section2D::circle(radius, r.integer("segments", 32, 3, 1024));
            if (b.geometryType == "cylinder")
            {
                b.mesh = makePrism(*b.section, b.length);
                return;
            }
            YAML::Node n = r.required("tip_length");
            const double tip = toNumber(r.file(), n, r.what() + ": 'tip_length'");
            if (!(tip > 0.0 && tip < b.length))
                r.fail(n, "'tip_length' must be in (0, length)");
            b.mesh = makeTippedPrism(*b.section, b.length, tip);
        }

        /** A prism of regular polygon section. */
        void readRegularPrism(MapReader &r, RigidBody &b)
        {
            b.sectionRotation = r.number("rotation", 0.0);
            b.section = Section2D::regular(r.integer("sides", 0, 3, 1024), feature(r, "circumradius"), b.sectionRotation);
            b.length = feature(r, "length");
            b.mesh = makePrism(*b.section, b.length);
        }

        /** A prism of any section (readSection). */
        void readPolygonPrism(MapReader &r, RigidBody &b)
        {
            b.section = readSection(r, r.what());
            b.length = feature(r, "length");
            b.mesh = makePrism(*b.section, b.length);
        }

        /** Hole \a index (0-based) of the block read by \a block, opening on its +z face; \a at receives its
            `at` node (where a hole that makes the block invalid is reported). */
        HoleInfo readBlockHole(const MapReader &block, const YAML::Node &node, std::size_t index, const Eigen::Vector3d &size,
                               std::set<std::string> &names, YAML::Node &at)
        {
            const std::string &file = block.file(), &what = block.what();
            MapReader h(file, node, what + ": hole " + std::to_string(index + 1));
            HoleInfo info;
            info.cut.name = h.name("name");
            if (!names.insert(info.cut.name).second)
                throw InputError(locationOf(file, h.required("name")), what + ": two holes are named '" + info.cut.name + "'");
            MapReader sec(file, h.required("section"), what + ": hole '" + info.cut.name + "': section");
            info.cut.section = readHoleSection(sec, info.rotation, true);
            sec.finish();
            at = h.required("at");
            info.cut.center = toVec2(file, at, what + ": hole '" + info.cut.name + "': 'at'");
            info.cut.through = h.boolean("through", false);
            if (info.cut.through && h.has("depth"))
                h.fail(h.required("depth"), "a through hole has no 'depth' (remove it, or set through: false "
                                            "for a blind hole)");
            if (!info.cut.through)
            {
                YAML::Node dn = h.required("depth");
                info.cut.depth = toNumber(file, dn, "hole '" + info.cut.name + "': 'depth'");
                if (!(info.cut.depth > 0.0 && info.cut.depth < size.z()))
                    h.fail(dn, "'depth' must be in (0, block height " + std::to_string(size.z()) +
                                   "); use through: true for a through hole");
            }
            h.finish();
            info.top = size.z() / 2;
            info.floor = info.cut.through ? -size.z() / 2 : size.z() / 2 - info.cut.depth;
            return info;
        }

        /** The block's mesh with its holes cut; when the generator refuses, the error points at the first hole
            that makes the block invalid (the shortest failing prefix of the holes). */
        TriangleMesh buildBlock(const MapReader &r, const Eigen::Vector3d &size, const std::vector<HoleCut> &cuts,
                                const std::vector<YAML::Node> &atNodes)
        {
            try
            {
                return makeBlockWithHoles(size, cuts);
            }
            catch (const std::invalid_argument &e)
            {
                for (std::size_t k = 1; k <= cuts.size(); ++k)
                {
                    try
                    {
                        makeBlockWithHoles(size, std::vector<HoleCut>(cuts.begin(), cuts.begin() + k));
                    }
                    catch (const std::invalid_argument &)
                    {
                        const std::string named = "hole '" + cuts[k - 1].name + "'";
                        const std::string problem = e.what();
                        throw InputError(locationOf(r.file(), atNodes[k - 1]),
                                         r.what() + ": " + (problem.find(named) == std::string::npos ? named + ": " : "") +
                                             problem);
                    }
                }
                throw;
            }
        }

        /** A box with prismatic holes (`holes:`, convex sections) cut into its +z face. */
        void readBlock(MapReader &r, RigidBody &b)
        {
            const Eigen::Vector3d s = readSize(r);
            std::vector<HoleCut> cuts;
            YAML::Node hs = r.optional("holes");
            if (hs && !hs.IsSequence())
                r.fail(hs, "'holes' must be a list");
            std::set<std::string> names;
            std::vector<YAML::Node> atNodes;
            for (std::size_t i = 0; hs && i < hs.size(); ++i)
            {
                atNodes.emplace_back();
                const HoleInfo info = readBlockHole(r, hs[i], i, s, names, atNodes.back());
                cuts.push_back(info.cut);
                b.holes.push_back(info);
            }
            b.mesh = buildBlock(r, s, cuts, atNodes);
        }

        /** A mesh file (STL, OBJ, PLY, DAE, ...), relative to the scene file, scaled by `scale`. */
        void readMeshFile(MapReader &r, RigidBody &b, const MeshLimits &limits)
        {
            YAML::Node fn = r.required("file");
            const std::string rel = toName(r.file(), fn, r.what() + ": 'file'");
            std::filesystem::path p(rel);
            if (p.is_relative())
                p = std::filesystem::path(r.file()).parent_path() / p;
            b.meshFile = p.lexically_normal().string();
            const double scale = r.positive("scale", 1.0);
            try
            {
                b.mesh = loadMeshFile(b.meshFile, scale, limits);
            }
            catch (const InputError &e)
            {
                throw InputError(locationOf(r.file(), fn), r.what() + ": " + e.what());
            }
            Eigen::Vector3d far = Eigen::Vector3d::Zero();
            for (const Eigen::Vector3d &v : b.mesh.vertices)
                far = far.cwiseMax(v.cwiseAbs());
            checkMagnitude(r, r.has("scale") ? r.required("scale") : fn, "the mesh, scaled by 'scale',", far);
        }
    }  // namespace

    void checkMagnitude(const MapReader &r, const YAML::Node &node, const std::string &what, const Eigen::Vector3d &v)
    {
        if (v.cwiseAbs().maxCoeff() <= kLargestLength)
            return;
        Eigen::Index axis = 0;
        const double reach = v.cwiseAbs().maxCoeff(&axis);
        std::ostringstream got;
        got << reach;
        const bool list = node.IsSequence() && node.size() == 3;
        r.fail(list ? node[static_cast<std::size_t>(axis)] : node, what + " reaches " + got.str() + " m; lengths are in metres and at most 1e4 (scale "
                     "millimetre meshes with 'scale: 0.001')");
    }

    double feature(MapReader &r, const std::string &key)
    {
        const double v = r.positive(key);
        if (v < 1e-6)
        {
            std::ostringstream got;
            got << v;
            r.fail(r.required(key), "'" + key + "' must be at least 1e-6 m, got " + got.str() + " (lengths are in metres)");
        }
        checkMagnitude(r, r.required(key), "'" + key + "'", Eigen::Vector3d(v, 0.0, 0.0));
        return v;
    }

    Eigen::Vector3d readSize(MapReader &r)
    {
        YAML::Node n = r.required("size");
        Eigen::Vector3d s = toVec3(r.file(), n, r.what() + ": 'size'");
        if (!(s.minCoeff() > 0.0))
            r.fail(n, "'size' must be positive in every axis");
        checkMagnitude(r, n, "'size'", s);
        return s;
    }

    Section2D readSection(MapReader &r, const std::string &what)
    {
        const std::string shape = r.oneOf("shape", {"circle", "regular", "rectangle", "polygon"}, "");
        try
        {
            if (shape == "circle")
                return Section2D::circle(feature(r, "radius"), r.integer("segments", 32, 3, 1024));
            if (shape == "regular")
                return Section2D::regular(r.integer("sides", 0, 3, 1024), feature(r, "circumradius"),
                                          r.number("rotation", 0.0));
            if (shape == "rectangle")
            {
                YAML::Node n = r.required("size");
                Eigen::Vector2d s = toVec2(r.file(), n, what + ": 'size'");
                if (!(s.minCoeff() > 0.0))
                    r.fail(n, "'size' must be positive");
                return Section2D::rectangle(s.x(), s.y());
            }
            YAML::Node n = r.required("vertices");
            if (!n.IsSequence())
                r.fail(n, "'vertices' must be a list of [x, y] points");
            std::vector<Eigen::Vector2d> vs;
            for (std::size_t i = 0; i < n.size(); ++i)
                vs.push_back(toVec2(r.file(), n[i], what + ": vertex " + std::to_string(i + 1)));
            try
            {
                return Section2D::polygon(vs);
            }
            catch (const std::invalid_argument &e)
            {
                r.fail(n, e.what());
            }
        }
        catch (const std::invalid_argument &e)
        {
            r.fail(r.node(), e.what());
        }
    }

    Section2D readHoleSection(MapReader &sec, double &rotation, bool convexOnly)
    {
        if (sec.has("rotation"))
            rotation = sec.number("rotation");
        Section2D section = readSection(sec, sec.what());
        if (convexOnly && !section.convex)
            sec.fail(sec.node(), "a block's holes must be convex (the block "
                                 "generator does not build the top face around a non-convex hole); "
                                 "model the part as a mesh with 'holes: detect', or declare the hole "
                                 "on a mesh");
        if (section.kind != Section2D::Kind::Regular && rotation != 0.0)
            section = section.rotated(rotation);
        return section;
    }

    void readGeometry(const std::string &file, const YAML::Node &node, RigidBody &b, const MeshLimits &limits)
    {
        const std::string what = "body '" + b.name + "': geometry";
        MapReader r(file, node, what);
        b.geometryType = r.oneOf("type", kGeometryTypes, "");
        const YAML::Node at = r.node();
        try
        {
            if (b.geometryType == "box")
                readBox(r, b);
            else if (b.geometryType == "cylinder" || b.geometryType == "tipped_cylinder")
                readCylinder(r, b);
            else if (b.geometryType == "prism")
                readRegularPrism(r, b);
            else if (b.geometryType == "polygon_prism")
                readPolygonPrism(r, b);
            else if (b.geometryType == "block")
                readBlock(r, b);
            else
                readMeshFile(r, b, limits);
            if (b.geometryType != "block")
                readMeshHoles(file, r, b);
            readMeshPegs(file, r, b);
        }
        catch (const std::invalid_argument &e)
        {
            throw InputError(locationOf(file, at), what + ": " + e.what());
        }
        r.finish();
    }
}  // namespace ompl_semantic::detail
