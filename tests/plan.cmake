# Tests of core/plan: the planner against brute force, on Mesa, and `patrol plan`.
patrol_add_test(TestPlanBruteForce LIBS patrol_core)
patrol_add_test(TestPlanMesa LIBS patrol_core)
patrol_add_test(TestPlanCli LIBS patrol_app GDAL::GDAL)
patrol_add_test(TestPlanMixture LIBS patrol_core)
patrol_add_test(TestRandomisedPlanner LIBS patrol_core)
patrol_add_test(TestWalkDiversifier LIBS patrol_core)
