// The places of a scene (`places:`): the inside of a body's hole, or a region of the workspace, each with its
// semantic attributes.
#include <map>
#include <set>

#include "SceneReading.h"
#include "ompl_semantic/environment/WorkspaceBounds.h"

namespace ompl_semantic::detail
{
    namespace
    {
        /** Each body's holes by name, built once per body that a place names, so that a board of many holes
            loads in time linear in them. */
        class HoleIndex
        {
        public:
            /** The hole of \a b named \a name (the last of that name, as a scan would find it), or nullptr. */
            const HoleInfo *find(const RigidBody *b, const std::string &name)
            {
                auto byName = holes_.find(b);
                if (byName == holes_.end())
                {
                    byName = holes_.emplace(b, std::map<std::string, const HoleInfo *>()).first;
                    for (const auto &hi : b->holes)
                        byName->second[hi.cut.name] = &hi;
                }
                const auto found = byName->second.find(name);
                return found == byName->second.end() ? nullptr : found->second;
            }

        private:
            std::map<const RigidBody *, std::map<std::string, const HoleInfo *>> holes_;
        };

        /** `hole: {body, hole}`: the place is the inside of that hole, in the hole's frame. */
        void readHolePlace(MapReader &r, const Scene &scene, HoleIndex &holes, Place &p)
        {
            const std::string &file = r.file();
            MapReader h(file, r.required("hole"), "place '" + p.name + "': hole");
            YAML::Node bn = h.required("body");
            p.body = toName(file, bn, "'body'");
            const RigidBody *b = scene.body(p.body);
            if (!b)
                h.fail(bn, "no body named '" + p.body + "'");
            YAML::Node hn = h.required("hole");
            p.hole = toName(file, hn, "'hole'");
            const HoleInfo *info = holes.find(b, p.hole);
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

        /** `region: {type: box | cylinder | prism, ...}`, centred on its pose, its axis along the pose's z. */
        void readPlaceRegion(MapReader &r, Place &p)
        {
            const std::string &file = r.file();
            MapReader g(file, r.required("region"), "place '" + p.name + "': region");
            const std::string type = g.oneOf("type", {"box", "cylinder", "prism"}, "");
            if (g.has("pose"))
                p.pose = readPose(file, g.required("pose"), g.what());
            try
            {
                double length = 0.0;
                if (type == "box")
                {
                    p.kind = Place::Kind::Box;
                    p.size = readSize(g);
                    p.section = Section2D::rectangle(p.size.x(), p.size.y());
                    length = p.size.z();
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
                    length = feature(g, "length");
                    p.shape = p.section->shapeName();
                }
                p.zMin = -length / 2;
                p.zMax = length / 2;
            }
            catch (const std::invalid_argument &e)
            {
                g.fail(g.node(), e.what());
            }
            g.finish();
        }

        /** Place \a index (0-based) of `places:`, named uniquely among \a names. */
        Place readPlace(const std::string &file, const YAML::Node &node, std::size_t index, const Scene &scene,
                        std::set<std::string> &names, HoleIndex &holes)
        {
            MapReader r(file, node, "place " + std::to_string(index + 1));
            Place p;
            p.where = r.location();
            p.name = readUniqueName(r, names, "places");
            if (int(r.has("hole")) + int(r.has("region")) + int(r.has("shaft")) != 1)
                r.fail(r.node(), "a place needs exactly one of 'hole' (the inside of a body's hole), 'shaft' (the "
                                 "free space around a fixed shaft) or 'region'");
            if (r.has("hole"))
                readHolePlace(r, scene, holes, p);
            else if (r.has("shaft"))
                readShaftPlace(r, scene, p);
            else
            {
                readPlaceRegion(r, p);
                if (const auto out = outsideWorkspace(scene.workspace, p.worldBounds()))
                    throw InputError(p.where, "place '" + p.name + "': the region lies (partly) outside the workspace, " + *out);
            }
            readAttributes(r, p);
            r.finish();
            return p;
        }
    }  // namespace

    void readAttributes(MapReader &r, Place &p)
    {
        if (r.has("complexity"))
            p.complexity = r.oneOf("complexity", {"free", "narrow"}, "");
        if (r.has("congestion"))
            p.congestion = r.oneOf("congestion", {"low", "medium", "high"}, "");
        if (r.has("shape"))
            p.shape = r.name("shape");
    }

    void readPlaces(MapReader &top, Scene &scene)
    {
        const YAML::Node places = top.optional("places");
        if (places && !places.IsSequence())
            top.fail(places, "'places' must be a list");
        std::set<std::string> names{scene.places.front().name};
        HoleIndex holes;
        for (std::size_t i = 0; places && i < places.size(); ++i)
            scene.places.push_back(readPlace(top.file(), places[i], i, scene, names, holes));
    }
}  // namespace ompl_semantic::detail
