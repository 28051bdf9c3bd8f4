# The generality suite of issue 12: structure of every scene of scenes/generality and the query of every
# action of config/generality (no planning).
ompl_semantic_add_test(generality_test_scenes test_generality_scenes.cpp ompl_semantic::ompl_semantic)
