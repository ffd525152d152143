# Tests of core/audit: every metric by hand, the areas, the feedback loop, and `patrol audit`.
patrol_add_test(TestAuditMetrics LIBS patrol_core)
patrol_add_test(TestAuditAreas LIBS patrol_core GDAL::GDAL)
patrol_add_test(TestFeedbackLoop LIBS patrol_core)
patrol_add_test(TestAuditCli LIBS patrol_app GDAL::GDAL)
