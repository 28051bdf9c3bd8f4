// One primitive action of an experiment or task file: its identity, object, reference and the keys of its identity.
#include <cmath>
#include <set>

#include "ompl_semantic/environment/YamlReader.h"
#include "ompl_semantic/query/ActionWords.h"
#include "ompl_semantic/query/Experiment.h"

namespace ompl_semantic
{
    namespace
    {
        const std::vector<std::string> knownRelations = {"shape_aligned", "point_to", "inside", "top", "down",
                                                         "front", "back", "left", "right"};

        SpatialConstraintSpec readConstraint(const std::string &file, const YAML::Node &node, const ActionSpec &a,
                                             std::size_t index)
        {
            SpatialConstraintSpec c;
            c.where = locationOf(file, node);
            c.subject = a.object;
            c.target = a.reference;
            if (node.IsScalar())
                c.relation = toName(file, node, "constraint");
            else
            {
                MapReader cr(file, node, "action '" + a.id + "': constraint " + std::to_string(index + 1));
                c.relation = cr.name("relation");
                c.subject = cr.name("object", a.object);
                c.target = cr.name("reference", a.reference);
                cr.finish();
            }
            for (const auto &k : knownRelations)
                if (k == c.relation)
                    return c;
            std::string list;
            for (const auto &k : knownRelations)
                list += (list.empty() ? "" : ", ") + k;
            throw InputError(c.where, "action '" + a.id + "': unknown spatial relation '" + c.relation + "' (known: " +
                                          list + ")");
        }

        MoveTarget readMoveTarget(const std::string &file, const YAML::Node &node, const std::string &what)
        {
            MapReader r(file, node, what + ": pose");
            MoveTarget t;
            t.where = r.location();
            t.pose.translation() = r.vec3("position");
            if (r.has("orientation"))
                t.pose.linear() = toQuaternion(file, r.required("orientation"), what + ": orientation").toRotationMatrix();
            t.atCentroid = r.oneOf("origin", {"frame", "centroid"}, "frame") == "centroid";
            r.finish();
            return t;
        }

        /** `depth: seated | full | METRES` of an insert. */
        void readDepth(MapReader &r, ActionSpec &a)
        {
            const YAML::Node d = r.required("depth");
            a.depthWhere = locationOf(r.file(), d);
            const std::string text = d.IsScalar() ? d.Scalar() : std::string();
            if (text == "seated" || text == "full")
            {
                a.depth = text;
                return;
            }
            a.depth = "metres";
            a.depthMetres = toNumber(r.file(), d, "action '" + a.id + "': 'depth' (seated, full or a depth in metres)");
            if (!(a.depthMetres > 0.0) || !std::isfinite(a.depthMetres))
                r.fail(d, "action '" + a.id + "': 'depth' must be seated, full or a positive depth in metres");
        }

        /** The keys only some identities have; each is refused, located, on the others. */
        void readIdentityKeys(MapReader &r, ActionSpec &a)
        {
            auto only = [&](const char *key, const std::string &identity) {
                if (r.has(key) && a.identity != identity)
                    r.fail(r.required(key), "action '" + a.id + "': '" + key + "' is a key of " + identity +
                                                " actions, not of " + a.identity);
            };
            only("upright", "put");
            only("face_down", "put");
            only("rest", "put");
            only("pose", "move");
            only("depth", "insert");
            if (a.identity == "insert" && r.has("depth"))
                readDepth(r, a);
            if (a.identity == "put")
            {
                a.upright = r.boolean("upright", false);
                if (r.has("face_down"))
                {
                    if (a.upright)
                        r.fail(r.required("face_down"), "action '" + a.id + "': give 'upright' or 'face_down', not both");
                    a.faceDown = r.unitVec3("face_down");
                }
                a.rest = r.boolean("rest", true);
            }
            if (a.identity == "move")
            {
                if (r.has("pose") == !a.reference.empty())
                    r.fail(r.node(), "action '" + a.id + "': a move needs exactly one of 'pose' (the goal pose) and "
                                                         "'reference' (a place)");
                if (r.has("pose"))
                    a.target = readMoveTarget(r.file(), r.required("pose"), "action '" + a.id + "'");
            }
        }
    }  // namespace

    ActionSpec readAction(const std::string &file, const YAML::Node &node, std::size_t index)
    {
        MapReader r(file, node, "action " + std::to_string(index + 1));
        ActionSpec a;
        a.where = r.location();
        a.id = r.name("id", "a" + std::to_string(index + 1));
        a.identity = r.oneOf("identity", {"insert", "extract", "put", "move", "mount"}, "");
        a.object = r.name("object");
        // A move may go to a pose instead of a place.
        a.reference = a.identity == "move" ? r.name("reference", "") : r.name("reference");
        if (r.has("constraints"))
        {
            YAML::Node cs = r.required("constraints");
            if (!cs.IsSequence())
                r.fail(cs, "'constraints' must be a list");
            for (std::size_t j = 0; j < cs.size(); ++j)
                a.constraints.push_back(readConstraint(file, cs[j], a, j));
        }
        a.severalGoals = r.oneOf("several_goals", {"union", "refuse"}, "union");
        readIdentityKeys(r, a);
        if (r.has("depends_on"))
        {
            YAML::Node d = r.required("depends_on");
            a.dependsWhere = locationOf(file, d);
            if (d.IsScalar())
                a.dependsOn.push_back(toName(file, d, "depends_on"));
            else if (d.IsSequence())
                for (std::size_t j = 0; j < d.size(); ++j)
                    a.dependsOn.push_back(toName(file, d[j], "depends_on"));
            else
                r.fail(d, "action '" + a.id + "': 'depends_on' must be an action id or a list of them");
        }
        r.finish();
        return a;
    }

    std::string describeAction(const std::string &identity, const std::string &object, const std::string &reference)
    {
        if (identity == "extract")
            return "extract " + object + " from " + reference;
        if (identity == "move")
            return "move " + object + " to " + (reference.empty() ? std::string("its goal pose") : reference);
        if (identity == "mount")
            return "mount " + object + " onto " + reference;
        return identity + " " + object + " into " + reference;
    }
}  // namespace ompl_semantic
