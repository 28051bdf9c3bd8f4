// `pegs:` of a movable mesh (docs/scene-format.md, "Pegs of movable parts"): declared pegs verified against the mesh,
// or `pegs: detect`; and the elements a part takes from its first peg.
#include <cmath>
#include <cstdio>
#include <set>

#include "SceneReading.h"
#include "ompl_semantic/features/Features.h"
#include "ompl_semantic/features/Pegs.h"

namespace ompl_semantic::detail
{
    namespace
    {
        /** A peg of the body frame from the features' frame convention (DeclaredPeg::frame, Peg.h). */
        PegInfo pegInfo(const std::string &name, const Eigen::Isometry3d &frame, const Section2D &section, double rotation,
                        double length, bool shoulder)
        {
            PegInfo p;
            p.name = name;
            p.tip = frame.translation();
            p.direction = -frame.linear().col(2);
            p.section = section;
            p.rotation = rotation;
            p.symmetricVector = frame.linear() * Eigen::Vector3d(std::cos(rotation), std::sin(rotation), 0.0);
            p.length = length;
            p.shoulder = shoulder;
            return p;
        }

        std::string pegSummary(const PegInfo &p, const std::string &how)
        {
            const Eigen::Vector3d a = p.direction, o = p.tip * 1000.0;
            char buf[384];
            std::snprintf(buf, sizeof buf,
                          "%s: %s, axis (%.4g, %.4g, %.4g), tip at (%.4g, %.4g, %.4g) mm, %s circumradius %s, width %s, "
                          "length %s, %s",
                          p.name.c_str(), how.c_str(), a.x() + 0.0, a.y() + 0.0, a.z() + 0.0, o.x() + 0.0, o.y() + 0.0,
                          o.z() + 0.0, p.section.shapeName().c_str(), features::mm(p.section.circumradius()).c_str(),
                          features::mm(p.section.minWidth()).c_str(), features::mm(p.length).c_str(),
                          p.shoulder ? "on a shoulder (the part stops at a socket's face)" : "the whole body is the prism");
            return buf;
        }

        /** Peg \a index (0-based) of a `pegs:` list, verified against the mesh. */
        PegInfo readDeclaredPeg(const std::string &file, const YAML::Node &node, std::size_t index, const RigidBody &b,
                                std::set<std::string> &names)
        {
            const std::string what = "body '" + b.name + "': geometry";
            MapReader r(file, node, what + ": peg " + std::to_string(index + 1));
            YAML::Node nn = r.required("name");
            features::DeclaredPeg d;
            d.name = r.name("name");
            if (!names.insert(d.name).second)
                throw InputError(locationOf(file, nn), what + ": two pegs are named '" + d.name + "'");
            const std::string pw = "body '" + b.name + "': peg '" + d.name + "'";
            YAML::Node atNode = r.required("at");
            const Eigen::Vector3d at = toVec3(file, atNode, pw + ": 'at'");
            checkMagnitude(r, atNode, "'at'", at);
            const Eigen::Vector3d direction = r.unitVec3("direction");
            MapReader sec(file, r.required("section"), pw + ": section");
            double rotation = 0.0;
            d.section = readHoleSection(sec, rotation, false);
            sec.finish();
            d.length = feature(r, "length");
            r.finish();
            d.frame = features::frameFromAxis(-direction, at);
            features::PegCheck check;
            try
            {
                check = features::verifyPeg(b.mesh, d);
            }
            catch (const features::FeatureError &e)
            {
                throw InputError(locationOf(file, node), "body '" + b.name + "': " + e.what());
            }
            PegInfo p = pegInfo(d.name, d.frame, d.section, rotation, d.length, check.shoulder);
            p.summary = pegSummary(p, "declared and verified");
            return p;
        }

        /** `pegs: detect`: the prismatic protrusions of the mesh whose outline the model can use. */
        void detectMeshPegs(const std::string &file, MapReader &r, const YAML::Node &ps, RigidBody &b)
        {
            const std::string mode = toName(file, ps, "body '" + b.name + "': geometry: 'pegs'");
            if (mode != "detect")
                r.fail(ps, "'pegs' must be 'detect' or a list of pegs, got '" + mode + "'");
            std::vector<features::DetectedPeg> found;
            try
            {
                found = features::detectPegs(b.mesh);
            }
            catch (const features::FeatureError &e)
            {
                r.fail(ps, std::string("pegs: detect: ") + e.what());
            }
            for (const auto &f : found)
            {
                Section2D section;
                try
                {
                    section = f.section.toSection2D();
                }
                catch (const std::invalid_argument &e)
                {
                    b.featureNotes.push_back(f.describe() + " (not a peg the model can use: " + e.what() + ")");
                    continue;
                }
                PegInfo p = pegInfo(f.name, f.frame, section, f.section.rotation, f.length, f.shoulder);
                p.summary = f.describe();
                b.pegs.push_back(p);
            }
            if (b.pegs.empty())
                r.fail(ps, "pegs: detect found no prismatic protrusion in the mesh of body '" + b.name + "'" +
                               (b.featureNotes.empty() ? std::string() : " that the model can use (" + b.featureNotes[0] + ")"));
        }
    }  // namespace

    void readMeshPegs(const std::string &file, MapReader &r, RigidBody &b)
    {
        YAML::Node ps = r.optional("pegs");
        if (!ps)
            return;
        if (b.geometryType != "mesh")
            r.fail(ps, "'pegs' are features of a mesh body (a generated prism, cylinder or box is a peg of itself)");
        if (!b.movable)
            r.fail(ps, "'pegs' are the mating features of a movable part; a fixed body's prism is a shaft (a place "
                       "with 'shaft: {body}')");
        if (ps.IsScalar())
            return detectMeshPegs(file, r, ps, b);
        if (!ps.IsSequence() || ps.size() == 0)
            r.fail(ps, "'pegs' must be 'detect' or a non-empty list of pegs");
        std::set<std::string> names;
        for (std::size_t i = 0; i < ps.size(); ++i)
            b.pegs.push_back(readDeclaredPeg(file, ps[i], i, b, names));
    }

    void pegElements(MapReader &r, RigidBody &b)
    {
        if (b.pegs.empty())
            return;
        if (b.elements.pointingDirection || b.elements.symmetricVector)
            throw InputError(locationOf(r.file(), r.required("elements")), "body '" + b.name + "' has pegs: its pointing direction and symmetric vector are "
                                           "those of its peg '" + b.pegs.front().name + "' (remove them from 'elements')");
        const PegInfo &p = b.pegs.front();
        b.elements.pointingDirection = p.direction;
        b.elements.symmetricVector = p.symmetricVector;
        if (!b.elements.centralAxis)
            b.elements.centralAxis = p.direction;
    }
}  // namespace ompl_semantic::detail
