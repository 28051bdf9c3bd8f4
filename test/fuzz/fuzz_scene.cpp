// libFuzzer target: scene YAML text through the loader of `ompl-semantic check` (parsing, validation,
// parametric mesh generation) and the FCL geometry of every body. The octree free space, the clearance
// measurement and the collision checks of the start poses are left out: they cost far more than the
// parsing per input. Bad input must end in InputError; any other exception escaping is a finding.
#include <cstddef>
#include <cstdint>

#include "FuzzUtil.h"
#include "ompl_semantic/environment/CollisionWorld.h"
#include "ompl_semantic/environment/InputError.h"
#include "ompl_semantic/environment/Scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string path = ompl_semantic::fuzz::writeInput(data, size, "scene.yaml");
    try
    {
        const ompl_semantic::Scene scene = ompl_semantic::loadScene(path);
        const auto bodies = ompl_semantic::makeSceneBodies(scene);
        (void)bodies;
    }
    catch (const ompl_semantic::InputError &)
    {
        // expected: bad input, reported with file:line:col
    }
    return 0;
}
