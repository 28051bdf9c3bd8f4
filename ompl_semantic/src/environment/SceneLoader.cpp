#include "ompl_semantic/environment/Scene.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "ompl_semantic/environment/YamlReader.h"
#include "ompl_semantic/features/Features.h"
#include "ompl_semantic/features/HoleOverlap.h"

namespace ompl_semantic
{
    namespace
    {
        const std::vector<std::string> kGeometryTypes = {"box",   "cylinder", "tipped_cylinder", "prism",
                                                         "polygon_prism", "block", "mesh"};

        /** A length that a solid is built from: positive and at least 1e-6 m (below that the welding
            tolerance cannot resolve it); the error points at the key's value. */
        double feature(MapReader &r, const std::string &key)
        {
            const double v = r.positive(key);
            if (v < 1e-6)
            {
                std::ostringstream got;
                got << v;
                r.fail(r.required(key), "'" + key + "' must be at least 1e-6 m, got " + got.str() +
                                            " (lengths are in metres)");
            }
            return v;
        }

        /** A size limit of the `limits` key: a positive integer. */
        std::size_t limit(MapReader &r, const std::string &key, std::size_t fallback)
        {
            if (!r.has(key))
                return fallback;
            YAML::Node n = r.required(key);
            const double v = toNumber(r.file(), n, r.what() + ": '" + key + "'");
            if (!(v >= 1.0) || v != std::floor(v) || v > 9.0e15)
                r.fail(n, "'" + key + "' must be a positive integer, got " + n.Scalar());
            return static_cast<std::size_t>(v);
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

        Eigen::Isometry3d readPose(const std::string &file, const YAML::Node &node, const std::string &what)
        {
            MapReader r(file, node, what + ": pose");
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.translation() = r.vec3("position", Eigen::Vector3d::Zero());
            if (r.has("orientation"))
                pose.linear() = toQuaternion(file, r.required("orientation"), what + ": orientation").toRotationMatrix();
            r.finish();
            return pose;
        }

        void readElements(const std::string &file, const YAML::Node &node, const std::string &what, GeometricElements &e)
        {
            MapReader r(file, node, what + ": elements");
            if (r.has("origin"))
                e.origin = r.vec3("origin");
            if (r.has("central_axis"))
                e.centralAxis = r.unitVec3("central_axis");
            if (r.has("pointing_direction"))
                e.pointingDirection = r.unitVec3("pointing_direction");
            if (r.has("opening_direction"))
                e.openingDirection = r.unitVec3("opening_direction");
            if (r.has("symmetric_vector"))
                e.symmetricVector = r.unitVec3("symmetric_vector");
            r.finish();
        }

        /** The hole of a mesh as a HoleInfo, the same structure as a block's hole, in its own frame. */
        HoleInfo meshHoleInfo(const std::string &name, const Section2D &section, double rotation, const Eigen::Isometry3d &frame,
                              double depth, bool through)
        {
            HoleInfo info;
            info.cut.name = name;
            info.cut.section = section;
            info.cut.center = Eigen::Vector2d::Zero();
            info.cut.depth = depth;
            info.cut.through = through;
            info.top = 0.0;
            info.floor = -depth;
            info.rotation = rotation;
            info.frame = frame;
            return info;
        }

        /** The first two holes of \a b (indices in b.holes) whose free prisms overlap (features::firstOverlap). */
        std::optional<std::pair<std::size_t, std::size_t>> overlappingHoles(const RigidBody &b)
        {
            std::vector<features::HolePrism> prisms;
            for (const auto &h : b.holes)
            {
                features::HolePrism p;
                for (double z : {h.top, h.floor})
                    for (const auto &v : h.cut.section.vertices)
                        p.vertices.push_back(h.frame * Eigen::Vector3d(v.x() + h.cut.center.x(), v.y() + h.cut.center.y(), z));
                prisms.push_back(std::move(p));
            }
            return features::firstOverlap(prisms);
        }

        /** `holes:` of a non-block body: `detect`, or a list of declared holes verified against the mesh. */
        void readMeshHoles(const std::string &file, MapReader &r, RigidBody &b)
        {
            YAML::Node hs = r.optional("holes");
            if (!hs)
                return;
            const std::string what = "body '" + b.name + "': geometry";
            if (hs.IsScalar())
            {
                const std::string mode = toName(file, hs, what + ": 'holes'");
                if (mode != "detect")
                    r.fail(hs, "'holes' must be 'detect' or a list of holes, got '" + mode + "'");
                std::vector<features::HoleFeature> found;
                try
                {
                    found = features::detectHoles(b.mesh);
                }
                catch (const features::FeatureError &e)
                {
                    r.fail(hs, std::string("holes: detect: ") + e.what());
                }
                for (const auto &h : found)
                {
                    Section2D section;
                    try
                    {
                        section = h.section.toSection2D();
                    }
                    catch (const std::invalid_argument &e)
                    {
                        b.featureNotes.push_back(h.describe() + " (not a place: " + e.what() + ")");
                        continue;
                    }
                    // A non-convex section keeps its outline as measured in the hole frame: its symmetric vector is
                    // the frame's x axis (rotation 0), and the fit's roll is measured from there.
                    HoleInfo info = meshHoleInfo(h.name, section, h.section.rotation, h.frame, h.depth, h.through);
                    info.detected = true;
                    info.summary = h.describe();
                    b.holes.push_back(info);
                }
                if (b.holes.empty())
                    r.fail(hs, "holes: detect found no prismatic hole in the mesh" +
                                   (b.featureNotes.empty() ? std::string() : " that the model can use (" + b.featureNotes[0] + ")"));
                if (const auto pair = overlappingHoles(b))
                    r.fail(hs, "holes: detect found holes '" + b.holes[pair->first].cut.name + "' and '" +
                                   b.holes[pair->second].cut.name + "' whose free volumes overlap (intersecting bores), which would make one region two "
                                   "places; declare the holes the task uses instead");
                return;
            }
            if (!hs.IsSequence())
                r.fail(hs, "'holes' must be 'detect' or a list of holes");
            std::set<std::string> names;
            for (std::size_t i = 0; i < hs.size(); ++i)
            {
                MapReader h(file, hs[i], what + ": hole " + std::to_string(i + 1));
                YAML::Node nn = h.required("name");
                const std::string name = h.name("name");
                if (!names.insert(name).second)
                    throw InputError(locationOf(file, nn), what + ": two holes are named '" + name + "'");
                const std::string hw = "body '" + b.name + "': hole '" + name + "'";
                YAML::Node atNode = h.required("at");
                const Eigen::Vector3d at = toVec3(file, atNode, hw + ": 'at'");
                const Eigen::Vector3d into = h.unitVec3("direction");
                MapReader sec(file, h.required("section"), hw + ": section");
                double rotation = 0.0;
                if (sec.has("rotation"))
                    rotation = sec.number("rotation");
                Section2D section = readSection(sec, sec.what());
                if (section.kind != Section2D::Kind::Regular && rotation != 0.0)
                    section = section.rotated(rotation);
                sec.finish();
                const bool through = h.boolean("through", false);
                double depth = 0.0;
                YAML::Node dn;
                if (through && h.has("depth"))
                    h.fail(h.required("depth"), "a through hole has no 'depth' (remove it, or set through: false for a blind hole)");
                if (!through)
                {
                    dn = h.required("depth");
                    depth = toNumber(file, dn, hw + ": 'depth'");
                    if (!(depth > 0.0))
                        h.fail(dn, "'depth' must be positive");
                }
                h.finish();
                features::DeclaredHole d;
                d.name = name;
                d.frame = features::frameFromAxis(-into, at);
                d.section = section;
                d.depth = depth;
                d.through = through;
                try
                {
                    depth = features::verifyHole(b.mesh, d);
                }
                catch (const features::FeatureError &e)
                {
                    throw InputError(locationOf(file, hs[i]), "body '" + b.name + "': " + e.what());
                }
                HoleInfo info = meshHoleInfo(name, section, rotation, d.frame, depth, through);
                {
                    const Eigen::Vector3d a = d.frame.linear().col(2), o = d.frame.translation() * 1000.0;
                    char buf[384];
                    std::snprintf(buf, sizeof buf,
                                  "%s: declared and verified, axis (%.4g, %.4g, %.4g) at (%.4g, %.4g, %.4g) mm, %s "
                                  "circumradius %s, width %s, %s, depth %s",
                                  name.c_str(), a.x() + 0.0, a.y() + 0.0, a.z() + 0.0, o.x() + 0.0, o.y() + 0.0, o.z() + 0.0,
                                  section.shapeName().c_str(), features::mm(section.circumradius()).c_str(),
                                  features::mm(section.minWidth()).c_str(), through ? "through" : "blind",
                                  features::mm(depth).c_str());
                    info.summary = buf;
                }
                b.holes.push_back(info);
            }
            if (const auto pair = overlappingHoles(b))
                throw InputError(locationOf(file, hs[pair->second]),
                                 "body '" + b.name + "': holes '" + b.holes[pair->first].cut.name + "' and '" +
                                     b.holes[pair->second].cut.name +
                                     "' overlap: their free volumes intersect, so one region of free space would be two "
                                     "places");
        }

        /** Elements, section and shape of a movable mesh without `elements`, inferred from its mesh. */
        void inferMeshPeg(const FileLocation &where, RigidBody &b)
        {
            features::PegFeature peg;
            try
            {
                peg = features::inferPeg(b.mesh);
            }
            catch (const features::AmbiguousAxisError &e)
            {
                throw InputError(where, "body '" + b.name + "': cannot infer its elements from the mesh: " + e.what());
            }
            catch (const features::FeatureError &e)
            {
                // Not a prism-like part: it stays a plain mesh without elements, and an action that needs them says so.
                b.featureNotes.push_back(std::string("no elements inferred: ") + e.what());
                return;
            }
            b.inferredElements = true;
            b.elements.origin = peg.origin;
            b.elements.centralAxis = peg.axis;
            b.elements.pointingDirection = peg.pointingDirection;
            b.elements.symmetricVector = peg.symmetricVector;
            b.shape = peg.shape;
            b.length = peg.length;
            // The environment model's sections lie in the body's xy plane, centred on its z axis.
            const bool alongZ = std::abs(std::abs(peg.axis.z()) - 1.0) < 1e-9;
            const bool centred = peg.origin.head<2>().norm() <= features::FeatureTolerances().length(peg.section.radius);
            if (alongZ && centred && peg.section.kind == features::SectionFit::Kind::NonConvex)
            {
                // A polygon outline, in the section frame's xy: expressed in the body's xy plane (the frame may be
                // turned about z, or flipped when the axis is -z), so that the section lies as the mesh does.
                std::vector<Eigen::Vector2d> outline;
                for (const auto &v : peg.section.outline)
                    outline.push_back((peg.sectionFrame.linear() * Eigen::Vector3d(v.x(), v.y(), 0.0)).head<2>());
                try
                {
                    b.section = Section2D::polygon(outline);
                    b.sectionRotation = 0.0;
                }
                catch (const std::invalid_argument &e)
                {
                    b.featureNotes.push_back("inferred section " + peg.section.describe() + ": " + e.what() +
                                             ": no clearance is computed for it");
                }
            }
            else if (alongZ && centred)
            {
                b.section = peg.section.toSection2D();
                b.sectionRotation = peg.section.rotation;
            }
            else
                b.featureNotes.push_back("inferred section " + peg.section.describe() +
                                         " is not centred on the body's z axis: no clearance is computed for it");
            char buf[256];
            std::snprintf(buf, sizeof buf, "inferred peg: axis (%.4g, %.4g, %.4g), pointing (%.4g, %.4g, %.4g), length %s, ",
                          peg.axis.x() + 0.0, peg.axis.y() + 0.0, peg.axis.z() + 0.0, peg.pointingDirection.x() + 0.0,
                          peg.pointingDirection.y() + 0.0, peg.pointingDirection.z() + 0.0, features::mm(peg.length).c_str());
            b.featureNotes.push_back(buf + peg.section.describe() + ", shape " + peg.shape);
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
                {
                    YAML::Node n = r.required("size");
                    Eigen::Vector3d s = toVec3(file, n, what + ": 'size'");
                    if (!(s.minCoeff() > 0.0))
                        r.fail(n, "'size' must be positive in every axis");
                    b.mesh = makeBox(s);
                    b.section = Section2D::rectangle(s.x(), s.y());
                    b.length = s.z();
                }
                else if (b.geometryType == "cylinder" || b.geometryType == "tipped_cylinder")
                {
                    const double radius = feature(r, "radius");
                    b.length = feature(r, "length");
                    b.section = Section2D::circle(radius, r.integer("segments", 32, 3, 1024));
                    if (b.geometryType == "cylinder")
                        b.mesh = makePrism(*b.section, b.length);
                    else
                    {
                        YAML::Node n = r.required("tip_length");
                        const double tip = toNumber(file, n, what + ": 'tip_length'");
                        if (!(tip > 0.0 && tip < b.length))
                            r.fail(n, "'tip_length' must be in (0, length)");
                        b.mesh = makeTippedPrism(*b.section, b.length, tip);
                    }
                }
                else if (b.geometryType == "prism")
                {
                    b.sectionRotation = r.number("rotation", 0.0);
                    b.section = Section2D::regular(r.integer("sides", 0, 3, 1024), feature(r, "circumradius"),
                                                   b.sectionRotation);
                    b.length = feature(r, "length");
                    b.mesh = makePrism(*b.section, b.length);
                }
                else if (b.geometryType == "polygon_prism")
                {
                    b.section = readSection(r, what);
                    b.length = feature(r, "length");
                    b.mesh = makePrism(*b.section, b.length);
                }
                else if (b.geometryType == "block")
                {
                    YAML::Node n = r.required("size");
                    Eigen::Vector3d s = toVec3(file, n, what + ": 'size'");
                    if (!(s.minCoeff() > 0.0))
                        r.fail(n, "'size' must be positive in every axis");
                    std::vector<HoleCut> cuts;
                    YAML::Node hs = r.optional("holes");
                    if (hs && !hs.IsSequence())
                        r.fail(hs, "'holes' must be a list");
                    std::set<std::string> names;
                    std::vector<YAML::Node> atNodes;
                    for (std::size_t i = 0; hs && i < hs.size(); ++i)
                    {
                        MapReader h(file, hs[i], what + ": hole " + std::to_string(i + 1));
                        HoleInfo info;
                        info.cut.name = h.name("name");
                        if (!names.insert(info.cut.name).second)
                            throw InputError(locationOf(file, h.required("name")),
                                             what + ": two holes are named '" + info.cut.name + "'");
                        MapReader sec(file, h.required("section"), what + ": hole '" + info.cut.name + "': section");
                        if (sec.has("rotation"))
                            info.rotation = sec.number("rotation");
                        info.cut.section = readSection(sec, sec.what());
                        if (!info.cut.section.convex)
                            sec.fail(sec.node(), "a block's holes must be convex (the block "
                                                 "generator does not build the top face around a non-convex hole); "
                                                 "model the part as a mesh with 'holes: detect', or declare the hole "
                                                 "on a mesh");
                        if (info.cut.section.kind != Section2D::Kind::Regular && info.rotation != 0.0)
                            info.cut.section = info.cut.section.rotated(info.rotation);
                        sec.finish();
                        atNodes.push_back(h.required("at"));
                        info.cut.center = toVec2(file, atNodes.back(), what + ": hole '" + info.cut.name + "': 'at'");
                        info.cut.through = h.boolean("through", false);
                        if (info.cut.through && h.has("depth"))
                            h.fail(h.required("depth"), "a through hole has no 'depth' (remove it, or set through: false "
                                                        "for a blind hole)");
                        if (!info.cut.through)
                        {
                            YAML::Node dn = h.required("depth");
                            info.cut.depth = toNumber(file, dn, "hole '" + info.cut.name + "': 'depth'");
                            if (!(info.cut.depth > 0.0 && info.cut.depth < s.z()))
                                h.fail(dn, "'depth' must be in (0, block height " + std::to_string(s.z()) +
                                               "); use through: true for a through hole");
                        }
                        h.finish();
                        info.top = s.z() / 2;
                        info.floor = info.cut.through ? -s.z() / 2 : s.z() / 2 - info.cut.depth;
                        cuts.push_back(info.cut);
                        b.holes.push_back(info);
                    }
                    try
                    {
                        b.mesh = makeBlockWithHoles(s, cuts);
                    }
                    catch (const std::invalid_argument &e)
                    {
                        // Point at the first hole that makes the block invalid: the shortest failing prefix.
                        for (std::size_t k = 1; k <= cuts.size(); ++k)
                        {
                            try
                            {
                                makeBlockWithHoles(s, std::vector<HoleCut>(cuts.begin(), cuts.begin() + k));
                            }
                            catch (const std::invalid_argument &)
                            {
                                const std::string named = "hole '" + cuts[k - 1].name + "'";
                                const std::string problem = e.what();
                                throw InputError(locationOf(file, atNodes[k - 1]),
                                                 what + ": " +
                                                     (problem.find(named) == std::string::npos ? named + ": " : "") +
                                                     problem);
                            }
                        }
                        throw;
                    }
                }
                else  // mesh
                {
                    YAML::Node fn = r.required("file");
                    const std::string rel = toName(file, fn, what + ": 'file'");
                    std::filesystem::path p(rel);
                    if (p.is_relative())
                        p = std::filesystem::path(file).parent_path() / p;
                    b.meshFile = p.lexically_normal().string();
                    const double scale = r.positive("scale", 1.0);
                    try
                    {
                        b.mesh = loadMeshFile(b.meshFile, scale, limits);
                    }
                    catch (const InputError &e)
                    {
                        throw InputError(locationOf(file, fn), what + ": " + e.what());
                    }
                }
                if (b.geometryType != "block")
                    readMeshHoles(file, r, b);
            }
            catch (const std::invalid_argument &e)
            {
                throw InputError(locationOf(file, at), what + ": " + e.what());
            }
            r.finish();
        }

        Place readPlaceRegion(const std::string &file, MapReader &r, Place p)
        {
            MapReader g(file, r.required("region"), "place '" + p.name + "': region");
            const std::string type = g.oneOf("type", {"box", "cylinder", "prism"}, "");
            if (g.has("pose"))
                p.pose = readPose(file, g.required("pose"), g.what());
            try
            {
                if (type == "box")
                {
                    p.kind = Place::Kind::Box;
                    YAML::Node n = g.required("size");
                    p.size = toVec3(file, n, g.what() + ": 'size'");
                    if (!(p.size.minCoeff() > 0.0))
                        g.fail(n, "'size' must be positive in every axis");
                    p.section = Section2D::rectangle(p.size.x(), p.size.y());
                    p.zMin = -p.size.z() / 2;
                    p.zMax = p.size.z() / 2;
                    p.shape = "cuboid";
                }
                else
                {
                    p.kind = type == "cylinder" ? Place::Kind::Cylinder : Place::Kind::Prism;
                    if (type == "cylinder")
                        p.section = Section2D::circle(feature(g, "radius"), g.integer("segments", 32, 3, 1024));
                    else
                    {
                        p.sectionRotation = g.number("rotation", 0.0);
                        p.section = Section2D::regular(g.integer("sides", 0, 3, 1024), feature(g, "circumradius"),
                                                       p.sectionRotation);
                    }
                    const double len = feature(g, "length");
                    p.zMin = -len / 2;
                    p.zMax = len / 2;
                    p.shape = p.section->shapeName();
                }
            }
            catch (const std::invalid_argument &e)
            {
                g.fail(g.node(), e.what());
            }
            g.finish();
            return p;
        }

        void readAttributes(MapReader &r, Place &p)
        {
            if (r.has("complexity"))
                p.complexity = r.oneOf("complexity", {"free", "narrow"}, "");
            if (r.has("congestion"))
                p.congestion = r.oneOf("congestion", {"low", "medium", "high"}, "");
            if (r.has("shape"))
                p.shape = r.name("shape");
        }

        bool insideWorkspace(const Eigen::AlignedBox3d &ws, const Eigen::AlignedBox3d &b)
        {
            return ws.contains(b);
        }
    }  // namespace

    bool Place::contains(const Eigen::Vector3d &p) const
    {
        if (kind == Kind::Default)
            return false;
        const Eigen::Vector3d q = pose.inverse() * p;
        if (q.z() < zMin || q.z() > zMax)
            return false;
        return section->signedDistance(q.head<2>() - sectionCenter) >= 0.0;
    }

    double Place::regionVolume() const
    {
        if (kind == Kind::Default)
            return 0.0;
        return section->area() * (zMax - zMin);
    }

    Eigen::AlignedBox3d Place::worldBounds() const
    {
        Eigen::AlignedBox3d box;
        if (kind == Kind::Default)
            return box;
        for (const auto &v : section->vertices)
            for (double z : {zMin, zMax})
                box.extend(pose * Eigen::Vector3d(v.x() + sectionCenter.x(), v.y() + sectionCenter.y(), z));
        return box;
    }

    const RigidBody *Scene::body(const std::string &n) const
    {
        for (const auto &b : bodies)
            if (b.name == n)
                return &b;
        return nullptr;
    }

    const Place *Scene::place(const std::string &n) const
    {
        for (const auto &p : places)
            if (p.name == n)
                return &p;
        return nullptr;
    }

    std::vector<std::string> Scene::movableBodies() const
    {
        std::vector<std::string> out;
        for (const auto &b : bodies)
            if (b.movable)
                out.push_back(b.name);
        return out;
    }

    Scene loadScene(const std::string &path)
    {
        const YAML::Node root = loadYamlFile(path);
        Scene scene;
        scene.file = path;
        MapReader top(path, root, "scene");
        scene.name = top.name("name", std::filesystem::path(path).parent_path().filename().string());
        if (top.has("units"))
        {
            YAML::Node u = top.required("units");
            const std::string units = toName(path, u, "'units'");
            if (units != "metres" && units != "meters" && units != "m")
                top.fail(u, "units must be metres (lengths in m, angles in rad, quaternions [w, x, y, z]); got '" +
                                units + "' (scale millimetre meshes with 'scale: 0.001')");
        }
        {
            MapReader ws(path, top.required("workspace"), "workspace");
            const Eigen::Vector3d lo = ws.vec3("min"), hi = ws.vec3("max");
            if (!((hi - lo).minCoeff() > 0.0))
                ws.fail(ws.node(), "'max' must exceed 'min' in every axis");
            scene.workspace = Eigen::AlignedBox3d(lo, hi);
            ws.finish();
        }
        if (top.has("free_space"))
        {
            MapReader fs(path, top.required("free_space"), "free_space");
            scene.octreeDepth = fs.integer("octree_depth", 7, 1, 10);
            fs.finish();
        }
        if (top.has("planning"))
        {
            MapReader pl(path, top.required("planning"), "planning");
            if (pl.has("motion_resolution"))
                scene.motionResolution = pl.positive("motion_resolution");
            pl.finish();
        }

        MeshLimits meshLimits;
        if (top.has("limits"))
        {
            MapReader lim(path, top.required("limits"), "limits");
            meshLimits.maxTriangles = limit(lim, "mesh_triangles", meshLimits.maxTriangles);
            meshLimits.maxBytes = limit(lim, "mesh_bytes", meshLimits.maxBytes);
            lim.finish();
        }

        // Default place first.
        Place def;
        def.name = "P1";
        def.kind = Place::Kind::Default;
        def.where = top.location();
        if (top.has("default_place"))
        {
            MapReader dp(path, top.required("default_place"), "default_place");
            def.where = dp.location();
            def.name = dp.name("name", "P1");
            readAttributes(dp, def);
            dp.finish();
        }
        if (!def.complexity)
            def.complexity = "free";
        scene.places.push_back(def);
        // Names seen so far, and each block's holes by name: looked up once per body and place, so that a board
        // of many holes loads in time linear in them.
        std::set<std::string> bodyNames, placeNames{def.name};
        std::map<const RigidBody *, std::map<std::string, const HoleInfo *>> holesByName;

        const YAML::Node bodies = top.required("bodies");
        if (!bodies.IsSequence() || bodies.size() == 0)
            top.fail(bodies, "'bodies' must be a non-empty list");
        for (std::size_t i = 0; i < bodies.size(); ++i)
        {
            MapReader r(path, bodies[i], "body " + std::to_string(i + 1));
            RigidBody b;
            b.where = r.location();
            YAML::Node nameNode = r.required("name");
            b.name = toName(path, nameNode, "body " + std::to_string(i + 1) + ": 'name'");
            if (!bodyNames.insert(b.name).second)
                throw InputError(locationOf(path, nameNode), "two bodies are named '" + b.name + "'");
            const std::string what = "body '" + b.name + "'";
            b.className = r.name("class");
            b.movable = r.oneOf("mobility", {"fixed", "movable"}, "fixed") == "movable";
            readGeometry(path, r.required("geometry"), b, meshLimits);
            if (r.has("pose"))
                b.pose = readPose(path, r.required("pose"), what);
            // Shape and default elements follow from the parametric geometry.
            if (b.section)
                b.shape = b.geometryType == "box" ? "cuboid" : b.section->shapeName();
            else
                b.shape = b.geometryType == "block" ? "block" : "mesh";
            if (b.section && b.geometryType != "block")
            {
                b.elements.origin = Eigen::Vector3d::Zero();
                b.elements.centralAxis = Eigen::Vector3d::UnitZ();
                // The leading face of a prism is its -z cap; a tipped cylinder leads with its tip (+z).
                b.elements.pointingDirection =
                    b.geometryType == "tipped_cylinder" ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(-Eigen::Vector3d::UnitZ());
                b.elements.symmetricVector = Eigen::Vector3d(std::cos(b.sectionRotation), std::sin(b.sectionRotation), 0.0);
            }
            if (r.has("semantics"))
            {
                MapReader s(path, r.required("semantics"), what + ": semantics");
                b.shape = s.name("shape", b.shape);
                b.colour = s.name("colour", "");
                b.function = s.name("function", "");
                s.finish();
            }
            const bool inferElements = b.geometryType == "mesh" && b.movable && !r.has("elements");
            const std::string givenShape = b.shape;  // "mesh" unless semantics: {shape} said otherwise
            if (r.has("elements"))
                readElements(path, r.required("elements"), what, b.elements);
            r.finish();

            const Eigen::AlignedBox3d local = b.mesh.bounds();
            const Eigen::AlignedBox3d world = b.mesh.transformed(b.pose).bounds();
            if ((local.sizes().array() > scene.workspace.sizes().array()).any())
            {
                std::ostringstream msg;
                msg << what << ": the body (" << local.sizes().maxCoeff() << " m across) is larger than the workspace ("
                    << scene.workspace.sizes().maxCoeff() << " m)";
                if (b.geometryType == "mesh")
                    msg << "; lengths are in metres: a mesh in millimetres needs 'scale: 0.001'";
                throw InputError(b.where, msg.str());
            }
            if (!insideWorkspace(scene.workspace, world))
                throw InputError(b.where, what + ": the body lies (partly) outside the workspace");
            if (inferElements)
            {
                inferMeshPeg(b.where, b);
                if (givenShape != "mesh")
                    b.shape = givenShape;  // semantics: {shape} wins over the inferred one
            }
            scene.bodies.push_back(std::move(b));
        }

        const YAML::Node places = top.optional("places");
        if (places && !places.IsSequence())
            top.fail(places, "'places' must be a list");
        for (std::size_t i = 0; places && i < places.size(); ++i)
        {
            MapReader r(path, places[i], "place " + std::to_string(i + 1));
            Place p;
            p.where = r.location();
            YAML::Node nameNode = r.required("name");
            p.name = toName(path, nameNode, "place " + std::to_string(i + 1) + ": 'name'");
            if (!placeNames.insert(p.name).second)
                throw InputError(locationOf(path, nameNode), "two places are named '" + p.name + "'");
            if (r.has("hole") == r.has("region"))
                r.fail(r.node(), "a place needs exactly one of 'hole' (the inside of a body's hole) or 'region'");
            if (r.has("hole"))
            {
                MapReader h(path, r.required("hole"), "place '" + p.name + "': hole");
                YAML::Node bn = h.required("body");
                p.body = toName(path, bn, "'body'");
                const RigidBody *b = scene.body(p.body);
                if (!b)
                    h.fail(bn, "no body named '" + p.body + "'");
                YAML::Node hn = h.required("hole");
                p.hole = toName(path, hn, "'hole'");
                auto byName = holesByName.find(b);
                if (byName == holesByName.end())
                {
                    byName = holesByName.emplace(b, std::map<std::string, const HoleInfo *>()).first;
                    for (const auto &hi : b->holes)
                        byName->second[hi.cut.name] = &hi;  // the last of a name, as a scan would find it
                }
                const auto found = byName->second.find(p.hole);
                const HoleInfo *info = found == byName->second.end() ? nullptr : found->second;
                if (!info)
                {
                    std::string known;
                    for (const auto &hi : b->holes)
                        known += (known.empty() ? "" : ", ") + hi.cut.name;
                    h.fail(hn, "body '" + p.body + "' has no hole named '" + p.hole + "'" +
                                   (known.empty() ? std::string(" (it has no holes)") : " (its holes: " + known + ")"));
                }
                h.finish();
                p.kind = Place::Kind::Hole;
                p.pose = b->pose * info->frame;
                p.section = info->cut.section;
                p.sectionCenter = info->cut.center;
                p.sectionRotation = info->rotation;
                p.zMin = info->floor;
                p.zMax = info->top;
                p.throughHole = info->cut.through;
                p.shape = info->cut.section.shapeName();
            }
            else
            {
                p = readPlaceRegion(path, r, p);
                if (!scene.workspace.contains(p.worldBounds()))
                    throw InputError(p.where, "place '" + p.name + "': the region lies (partly) outside the workspace");
            }
            readAttributes(r, p);
            r.finish();
            scene.places.push_back(std::move(p));
        }
        top.finish();
        return scene;
    }
}  // namespace ompl_semantic
