# Environment layer: meshes, collision checking, free-space model.
ompl_semantic_add_test(test_env_mesh test_mesh.cpp ompl_semantic::ompl_semantic)
ompl_semantic_add_test(test_env_collision test_collision.cpp ompl_semantic::ompl_semantic)
ompl_semantic_add_test(test_env_freespace test_freespace.cpp ompl_semantic::ompl_semantic)
ompl_semantic_add_test(test_env_scaling test_scaling.cpp ompl_semantic::ompl_semantic)
ompl_semantic_add_test(test_env_nonconvex test_nonconvex.cpp ompl_semantic::ompl_semantic)
ompl_semantic_add_test(test_env_workspace_bounds test_workspace_bounds.cpp ompl_semantic::ompl_semantic)
