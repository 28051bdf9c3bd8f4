// The fit of a moving part's bore on a fixed shaft, from the two sections (docs/onto.md).
#include "ompl_semantic/environment/OntoFit.h"

#include <algorithm>

namespace ompl_semantic
{
    BoreFit boreFit(const HoleInfo &bore, const RigidBody &shaftBody)
    {
        BoreFit f;
        f.bore = &bore;
        // Both sections turned so that their symmetric vectors are the x axis; a blind bore is entered mouth first,
        // turned over, so its section is seen mirrored from the shaft's side.
        Section2D outer = bore.cut.section.rotated(-bore.rotation);
        if (!bore.cut.through)
        {
            for (auto &v : outer.vertices)
                v.y() = -v.y();
            std::reverse(outer.vertices.begin(), outer.vertices.end());
        }
        const Section2D inner = shaftBody.section->rotated(-shaftBody.sectionRotation);
        f.clearance = sectionClearance(inner, outer, &f.roll);
        const int a = inner.kind == Section2D::Kind::Circle ? 0 : inner.symmetryOrder();
        const int b = outer.kind == Section2D::Kind::Circle ? 0 : outer.symmetryOrder();
        f.rollOrder = a == 0 || b == 0 ? 0 : std::max(1, std::min(a, b));
        return f;
    }

    BoreFit bestBoreFit(const RigidBody &part, const RigidBody &shaftBody)
    {
        BoreFit best;
        if (!shaftBody.section)
            return best;
        for (const auto &h : part.holes)
        {
            const BoreFit f = boreFit(h, shaftBody);
            if (!best.bore || f.clearance > best.clearance)
                best = f;
        }
        return best;
    }

    std::vector<Clearance> ontoClearances(const Scene &scene)
    {
        std::vector<Clearance> out;
        for (const auto &part : scene.bodies)
        {
            if (!part.movable || part.holes.empty())
                continue;
            for (const auto &p : scene.places)
            {
                const RigidBody *shaft = p.onto ? scene.body(p.body) : nullptr;
                if (!shaft || !shaft->section)
                    continue;
                const BoreFit f = bestBoreFit(part, *shaft);
                Clearance c;
                c.body = part.name;
                c.place = p.name;
                c.sameShape = true;  // a bore fits a shaft by its sections, whatever their shape names
                c.section = f.clearance;
                c.width = shaft->section->minWidth();
                c.roll = f.roll;
                out.push_back(c);
            }
        }
        return out;
    }
}  // namespace ompl_semantic
