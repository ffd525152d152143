# Tests of the environment, the greedy baseline and the coverage metrics.
patrol_add_test(TestEnvTraces LIBS patrol_core)
patrol_add_test(TestEnvWorkedExamples LIBS patrol_core)
patrol_add_test(TestMetricsCoverage LIBS patrol_core)
patrol_add_test(TestEnvReset LIBS patrol_core)
patrol_add_test(TestGreedyPolicy LIBS patrol_core)
patrol_add_test(TestEvaluationCli LIBS patrol_app)
patrol_add_test(TestGreedyMesa LIBS patrol_core GDAL::GDAL)
