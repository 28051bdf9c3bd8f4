// The place around a fixed shaft (`places: - {name, shaft: {body}}`, docs/onto.md): the free space a bore slides
// down when a part with a hole goes onto the shaft. It is modelled as a hole-like place of the shaft's section
// grown by a margin, along the shaft's axis, whose top opening is the shaft's tip, so that the free-space model
// gives it an opening border above the tip exactly as it gives one at a hole's mouth (FreeSpace::addHoleOpenings)
// and the strategies align the moving part there with their key configurations.
#include <algorithm>

#include "SceneReading.h"

namespace ompl_semantic::detail
{
    void readShaftPlace(MapReader &r, const Scene &scene, Place &p)
    {
        const std::string &file = r.file();
        MapReader s(file, r.required("shaft"), "place '" + p.name + "': shaft");
        YAML::Node bn = s.required("body");
        p.body = toName(file, bn, "'body'");
        const RigidBody *b = scene.body(p.body);
        if (!b)
            s.fail(bn, "no body named '" + p.body + "'");
        if (b->movable)
            s.fail(bn, "body '" + p.body + "' is movable: a shaft place needs a fixed shaft (mount the movable part "
                       "onto it instead)");
        if (!b->section || b->length <= 0.0)
            s.fail(bn, "body '" + p.body + "' (" + b->geometryType + ") has no prism section along its z: a shaft is a "
                       "cylinder, prism, polygon_prism or tipped_cylinder body");
        s.finish();
        p.kind = Place::Kind::Hole;
        p.onto = true;
        p.pose = b->pose;
        // The annulus where a bore's wall travels: the shaft's circumcircle grown by a quarter (at least 2 mm),
        // so that the free cells next to the shaft are this place's and the opening border spans a bore's mouth.
        const double r0 = b->section->circumradius();
        p.section = Section2D::circle(r0 + std::max(0.25 * r0, 2e-3), 32);
        p.sectionCenter = Eigen::Vector2d::Zero();
        p.sectionRotation = b->sectionRotation;
        p.zMin = -0.5 * b->length;
        p.zMax = 0.5 * b->length;
        p.throughHole = false;
        p.shape = b->section->shapeName();
    }
}  // namespace ompl_semantic::detail
