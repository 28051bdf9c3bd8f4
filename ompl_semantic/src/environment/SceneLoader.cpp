// loadScene: a scene file read block by block, in the order a reader of the file meets them: the settings
// (units, workspace, free space, planning, limits), the default place, the bodies, the places.
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "SceneReading.h"
#include "ompl_semantic/environment/WorkspaceBounds.h"

namespace ompl_semantic
{
    namespace
    {
        using namespace detail;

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

        /** `units:` may only confirm metres. */
        void readUnits(MapReader &top)
        {
            if (!top.has("units"))
                return;
            YAML::Node u = top.required("units");
            const std::string units = toName(top.file(), u, "'units'");
            if (units != "metres" && units != "meters" && units != "m")
                top.fail(u, "units must be metres (lengths in m, angles in rad, quaternions [w, x, y, z]); got '" + units +
                                "' (scale millimetre meshes with 'scale: 0.001')");
        }

        /** `workspace: {min, max}`. */
        Eigen::AlignedBox3d readWorkspace(MapReader &top)
        {
            MapReader ws(top.file(), top.required("workspace"), "workspace");
            const Eigen::Vector3d lo = ws.vec3("min"), hi = ws.vec3("max");
            if (!((hi - lo).minCoeff() > 0.0))
                ws.fail(ws.node(), "'max' must exceed 'min' in every axis");
            detail::checkMagnitude(ws, ws.required("min"), "'min'", lo);
            detail::checkMagnitude(ws, ws.required("max"), "'max'", hi);
            ws.finish();
            return Eigen::AlignedBox3d(lo, hi);
        }

        /** `free_space: {octree_depth}` and `planning: {motion_resolution}`. */
        void readModelSettings(MapReader &top, Scene &scene)
        {
            if (top.has("free_space"))
            {
                MapReader fs(top.file(), top.required("free_space"), "free_space");
                scene.octreeDepth = fs.integer("octree_depth", 7, 1, 10);
                fs.finish();
            }
            if (top.has("planning"))
            {
                MapReader pl(top.file(), top.required("planning"), "planning");
                if (pl.has("motion_resolution"))
                    scene.motionResolution = pl.positive("motion_resolution");
                pl.finish();
            }
        }

        /** `limits: {mesh_triangles, mesh_bytes}`: what a mesh file may hold. */
        MeshLimits readLimits(MapReader &top)
        {
            MeshLimits limits;
            if (!top.has("limits"))
                return limits;
            MapReader lim(top.file(), top.required("limits"), "limits");
            limits.maxTriangles = limit(lim, "mesh_triangles", limits.maxTriangles);
            limits.maxBytes = limit(lim, "mesh_bytes", limits.maxBytes);
            lim.finish();
            return limits;
        }

        /** The default place (P1 unless `default_place` names it): the free space no other place covers. */
        Place readDefaultPlace(MapReader &top)
        {
            Place def;
            def.name = "P1";
            def.kind = Place::Kind::Default;
            def.where = top.location();
            if (top.has("default_place"))
            {
                MapReader dp(top.file(), top.required("default_place"), "default_place");
                def.where = dp.location();
                def.name = dp.name("name", "P1");
                readAttributes(dp, def);
                dp.finish();
            }
            if (!def.complexity)
                def.complexity = "free";
            return def;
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

        /** Shape and default elements follow from the parametric geometry: a prism's axis is its z, its leading
            face the -z cap (a tipped cylinder leads with its tip, +z), its symmetric vector its section's roll. */
        void parametricElements(RigidBody &b)
        {
            if (b.section)
                b.shape = b.geometryType == "box" ? "cuboid" : b.section->shapeName();
            else
                b.shape = b.geometryType == "block" ? "block" : "mesh";
            if (!b.section || b.geometryType == "block")
                return;
            b.elements.origin = Eigen::Vector3d::Zero();
            b.elements.centralAxis = Eigen::Vector3d::UnitZ();
            b.elements.pointingDirection =
                b.geometryType == "tipped_cylinder" ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(-Eigen::Vector3d::UnitZ());
            b.elements.symmetricVector = Eigen::Vector3d(std::cos(b.sectionRotation), std::sin(b.sectionRotation), 0.0);
        }

        /** `semantics: {shape, colour, function}`. */
        void readSemantics(MapReader &r, const std::string &what, RigidBody &b)
        {
            MapReader s(r.file(), r.required("semantics"), what + ": semantics");
            b.shape = s.name("shape", b.shape);
            b.colour = s.name("colour", "");
            b.function = s.name("function", "");
            s.finish();
        }

        /** A body must fit in the workspace and lie inside it at its pose. */
        void checkInWorkspace(const RigidBody &b, const Eigen::AlignedBox3d &workspace)
        {
            const std::string what = "body '" + b.name + "'";
            const Eigen::AlignedBox3d local = b.mesh.bounds();
            const Eigen::AlignedBox3d world = b.mesh.transformed(b.pose).bounds();
            if ((local.sizes().array() > workspace.sizes().array()).any())
            {
                std::ostringstream msg;
                msg << what << ": the body (" << local.sizes().maxCoeff() << " m across) is larger than the workspace ("
                    << workspace.sizes().maxCoeff() << " m)";
                if (b.geometryType == "mesh")
                    msg << "; lengths are in metres: a mesh in millimetres needs 'scale: 0.001'";
                throw InputError(b.where, msg.str());
            }
            if (const auto out = outsideWorkspace(workspace, world))
                throw InputError(b.where, what + ": the body lies (partly) outside the workspace, " + *out);
        }

        /** Body \a index (0-based) of `bodies:`, named uniquely among \a names: its geometric layer (geometry,
            pose), its semantic layer (class, mobility, shape, elements given or inferred from its mesh). */
        RigidBody readBody(const std::string &path, const YAML::Node &node, std::size_t index, const Scene &scene,
                           const MeshLimits &meshLimits, std::set<std::string> &names)
        {
            MapReader r(path, node, "body " + std::to_string(index + 1));
            RigidBody b;
            b.where = r.location();
            b.name = readUniqueName(r, names, "bodies");
            const std::string what = "body '" + b.name + "'";
            b.className = r.name("class");
            b.movable = r.oneOf("mobility", {"fixed", "movable"}, "fixed") == "movable";
            readGeometry(path, r.required("geometry"), b, meshLimits);
            if (r.has("pose"))
                b.pose = readPose(path, r.required("pose"), what);
            parametricElements(b);
            if (r.has("semantics"))
                readSemantics(r, what, b);
            const bool inferElements = b.geometryType == "mesh" && b.movable && !r.has("elements") && b.pegs.empty();
            const std::string givenShape = b.shape;  // "mesh" unless semantics: {shape} said otherwise
            if (r.has("elements"))
                readElements(path, r.required("elements"), what, b.elements);
            pegElements(r, b);
            r.finish();
            checkInWorkspace(b, scene.workspace);
            if (inferElements)
            {
                inferMeshPeg(b.where, b);
                if (givenShape != "mesh")
                    b.shape = givenShape;  // semantics: {shape} wins over the inferred one
            }
            return b;
        }

        /** `bodies:`, a non-empty list. */
        void readBodies(MapReader &top, const MeshLimits &meshLimits, Scene &scene)
        {
            const YAML::Node bodies = top.required("bodies");
            if (!bodies.IsSequence() || bodies.size() == 0)
                top.fail(bodies, "'bodies' must be a non-empty list");
            std::set<std::string> names;
            for (std::size_t i = 0; i < bodies.size(); ++i)
                scene.bodies.push_back(readBody(top.file(), bodies[i], i, scene, meshLimits, names));
        }
    }  // namespace

    std::string detail::readUniqueName(MapReader &r, std::set<std::string> &names, const std::string &plural)
    {
        YAML::Node nameNode = r.required("name");
        std::string name = toName(r.file(), nameNode, r.what() + ": 'name'");
        if (!names.insert(name).second)
            throw InputError(locationOf(r.file(), nameNode), "two " + plural + " are named '" + name + "'");
        return name;
    }

    Eigen::Isometry3d detail::readPose(const std::string &file, const YAML::Node &node, const std::string &what)
    {
        MapReader r(file, node, what + ": pose");
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = r.vec3("position", Eigen::Vector3d::Zero());
        if (r.has("position"))
            checkMagnitude(r, r.required("position"), "'position'", pose.translation());
        if (r.has("orientation"))
            pose.linear() = toQuaternion(file, r.required("orientation"), what + ": orientation").toRotationMatrix();
        r.finish();
        return pose;
    }

    Scene loadScene(const std::string &path)
    {
        const YAML::Node root = loadYamlFile(path);
        Scene scene;
        scene.file = path;
        MapReader top(path, root, "scene");
        scene.name = top.name("name", std::filesystem::path(path).parent_path().filename().string());
        readUnits(top);
        scene.workspace = readWorkspace(top);
        readModelSettings(top, scene);
        const MeshLimits meshLimits = readLimits(top);
        scene.places.push_back(readDefaultPlace(top));
        readBodies(top, meshLimits, scene);
        readPlaces(top, scene);
        top.finish();
        return scene;
    }
}  // namespace ompl_semantic
