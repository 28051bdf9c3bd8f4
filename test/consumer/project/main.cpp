// Loads a scene with the installed library and prints the number of its bodies.
#include <iostream>

#include <ompl_semantic/environment/Scene.h>

int main(int argc, char **argv)
{
    if (argc != 2)
    {
        std::cerr << "usage: consumer SCENE.yaml\n";
        return 2;
    }
    try
    {
        const ompl_semantic::Scene scene = ompl_semantic::loadScene(argv[1]);
        std::cout << "scene " << scene.name << "\n";
        std::cout << "bodies: " << scene.bodies.size() << "\n";
        return 0;
    }
    catch (const ompl_semantic::InputError &e)
    {
        std::cerr << e.what() << "\n";
        return 2;
    }
}
