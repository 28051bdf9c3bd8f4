# The polygon room alone: linked against nothing but itself (and Eigen), which keeps it free of OMPL and FCL.
ompl_semantic_add_test(test_polygon test_polygon.cpp ompl_semantic::polygon)
