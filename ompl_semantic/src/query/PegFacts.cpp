#include "ompl_semantic/query/PegFacts.h"

namespace ompl_semantic
{
    namespace dl = datalog;

    std::string pegSymbol(const std::string &part, const std::string &peg)
    {
        return part + "_" + peg;
    }

    void emitPegFacts(const Environment &env, dl::KnowledgeBase &kb)
    {
        const Scene &scene = env.scene();
        for (const auto &b : scene.bodies)
            for (const auto &g : b.pegs)
            {
                const std::string id = pegSymbol(b.name, g.name);
                if (scene.body(id) || scene.place(id))
                    throw InputError(b.where, "body '" + b.name + "': its peg '" + g.name + "' is '" + id +
                                                  "' in the facts, which is already the name of a body or a place; "
                                                  "rename the peg");
                const std::string s = "scene " + scene.file + ": body " + b.name + ", peg " + g.name;
                const Eigen::Vector3d d = b.pose.linear() * g.direction;
                kb.addFact("has_peg", {dl::Value::symbol(b.name), dl::Value::symbol(id)}, s);
                kb.addFact("peg_of", {dl::Value::symbol(id), dl::Value::symbol(b.name)}, s);
                kb.addFact("instance_of", {dl::Value::symbol(id), dl::Value::symbol("PegFeature")}, s);
                kb.addFact("has_shape", {dl::Value::symbol(id), dl::Value::symbol(g.shape())}, s);
                kb.addFact("section_width", {dl::Value::symbol(id), dl::Value::number(g.section.minWidth())}, s);
                kb.addFact("peg_length", {dl::Value::symbol(id), dl::Value::number(g.length)}, s);
                kb.addFact("has_pointing_direction", {dl::Value::symbol(id), dl::Value::vec3(d.x(), d.y(), d.z())}, s);
                if (g.shoulder)
                    kb.addFact("on_shoulder", {dl::Value::symbol(id)}, s);
            }
    }
}  // namespace ompl_semantic
