# Mesh features: slicing, section classification, hole detection and verification, peg inference.
ompl_semantic_add_test(test_features_slice test_slice.cpp ompl_semantic::ompl_semantic)
ompl_semantic_add_test(test_features_holes test_holes.cpp ompl_semantic::ompl_semantic)
ompl_semantic_add_test(test_features_external test_external.cpp ompl_semantic::ompl_semantic)
ompl_semantic_add_test(test_features_factory_plan test_factory_plan.cpp ompl_semantic::ompl_semantic)
ompl_semantic_add_test(test_features_scene_holes test_scene_holes.cpp ompl_semantic::ompl_semantic)
