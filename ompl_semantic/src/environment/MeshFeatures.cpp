// What a mesh body's features give the environment model: its holes (`holes: detect`, or declared and verified
// against the mesh) and, for a movable mesh without `elements`, its peg (axis, section, shape, leading face).
#include <cmath>
#include <cstdio>
#include <set>

#include "SceneReading.h"
#include "ompl_semantic/features/Features.h"
#include "ompl_semantic/features/HoleOverlap.h"

namespace ompl_semantic::detail
{
    namespace
    {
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

        /** `holes: detect`: every prismatic hole found in the mesh whose outline the model can use. */
        void detectMeshHoles(const std::string &file, MapReader &r, const YAML::Node &hs, RigidBody &b)
        {
            const std::string mode = toName(file, hs, "body '" + b.name + "': geometry: 'holes'");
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
        }

        /** A declared hole as read: where it opens, which way it goes into the mesh, its section and depth (0 for
            a through hole, until verified). */
        struct DeclaredMeshHole
        {
            features::DeclaredHole hole;
            double rotation = 0.0;
        };

        /** Hole \a index (0-based) of a `holes:` list, with a name not in \a names. */
        DeclaredMeshHole readDeclaredHole(const std::string &file, const YAML::Node &node, std::size_t index, const RigidBody &b,
                                          std::set<std::string> &names)
        {
            const std::string what = "body '" + b.name + "': geometry";
            MapReader h(file, node, what + ": hole " + std::to_string(index + 1));
            YAML::Node nn = h.required("name");
            DeclaredMeshHole d;
            d.hole.name = h.name("name");
            if (!names.insert(d.hole.name).second)
                throw InputError(locationOf(file, nn), what + ": two holes are named '" + d.hole.name + "'");
            const std::string hw = "body '" + b.name + "': hole '" + d.hole.name + "'";
            YAML::Node atNode = h.required("at");
            const Eigen::Vector3d at = toVec3(file, atNode, hw + ": 'at'");
            const Eigen::Vector3d into = h.unitVec3("direction");
            MapReader sec(file, h.required("section"), hw + ": section");
            d.hole.section = readHoleSection(sec, d.rotation, false);
            sec.finish();
            d.hole.through = h.boolean("through", false);
            if (d.hole.through && h.has("depth"))
                h.fail(h.required("depth"), "a through hole has no 'depth' (remove it, or set through: false for a blind hole)");
            if (!d.hole.through)
            {
                YAML::Node dn = h.required("depth");
                d.hole.depth = toNumber(file, dn, hw + ": 'depth'");
                if (!(d.hole.depth > 0.0))
                    h.fail(dn, "'depth' must be positive");
            }
            h.finish();
            d.hole.frame = features::frameFromAxis(-into, at);
            return d;
        }

        /** What `check` prints of a declared hole once verified, with its measured \a depth. */
        std::string declaredSummary(const features::DeclaredHole &d, double depth)
        {
            const Eigen::Vector3d a = d.frame.linear().col(2), o = d.frame.translation() * 1000.0;
            char buf[384];
            std::snprintf(buf, sizeof buf,
                          "%s: declared and verified, axis (%.4g, %.4g, %.4g) at (%.4g, %.4g, %.4g) mm, %s "
                          "circumradius %s, width %s, %s, depth %s",
                          d.name.c_str(), a.x() + 0.0, a.y() + 0.0, a.z() + 0.0, o.x() + 0.0, o.y() + 0.0, o.z() + 0.0,
                          d.section.shapeName().c_str(), features::mm(d.section.circumradius()).c_str(),
                          features::mm(d.section.minWidth()).c_str(), d.through ? "through" : "blind",
                          features::mm(depth).c_str());
            return buf;
        }

        /** `holes: [...]`: each declared hole verified against the mesh (which measures a through hole's depth). */
        void declareMeshHoles(const std::string &file, const YAML::Node &hs, RigidBody &b)
        {
            std::set<std::string> names;
            for (std::size_t i = 0; i < hs.size(); ++i)
            {
                const DeclaredMeshHole d = readDeclaredHole(file, hs[i], i, b, names);
                double depth = 0.0;
                try
                {
                    depth = features::verifyHole(b.mesh, d.hole);
                }
                catch (const features::FeatureError &e)
                {
                    throw InputError(locationOf(file, hs[i]), "body '" + b.name + "': " + e.what());
                }
                HoleInfo info = meshHoleInfo(d.hole.name, d.hole.section, d.rotation, d.hole.frame, depth, d.hole.through);
                info.summary = declaredSummary(d.hole, depth);
                b.holes.push_back(info);
            }
            if (const auto pair = overlappingHoles(b))
                throw InputError(locationOf(file, hs[pair->second]),
                                 "body '" + b.name + "': holes '" + b.holes[pair->first].cut.name + "' and '" +
                                     b.holes[pair->second].cut.name +
                                     "' overlap: their free volumes intersect, so one region of free space would be two "
                                     "places");
        }

        /** The inferred peg's section in the body's xy plane, when it lies there (axis along z, centred). */
        void inferredSection(const features::PegFeature &peg, RigidBody &b)
        {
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
        }
    }  // namespace

    void readMeshHoles(const std::string &file, MapReader &r, RigidBody &b)
    {
        YAML::Node hs = r.optional("holes");
        if (!hs)
            return;
        if (hs.IsScalar())
            return detectMeshHoles(file, r, hs, b);
        if (!hs.IsSequence())
            r.fail(hs, "'holes' must be 'detect' or a list of holes");
        declareMeshHoles(file, hs, b);
    }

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
        inferredSection(peg, b);
        char buf[256];
        std::snprintf(buf, sizeof buf, "inferred peg: axis (%.4g, %.4g, %.4g), pointing (%.4g, %.4g, %.4g), length %s, ",
                      peg.axis.x() + 0.0, peg.axis.y() + 0.0, peg.axis.z() + 0.0, peg.pointingDirection.x() + 0.0,
                      peg.pointingDirection.y() + 0.0, peg.pointingDirection.z() + 0.0, features::mm(peg.length).c_str());
        b.featureNotes.push_back(buf + peg.section.describe() + ", shape " + peg.shape);
    }
}  // namespace ompl_semantic::detail
