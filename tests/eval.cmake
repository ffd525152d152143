# Tests of core/eval: the comparison table and the patrol-count study.
patrol_add_test(TestComparisonTable LIBS patrol_core)
patrol_add_test(TestPatrolCountStudy LIBS patrol_core GDAL::GDAL)
add_dependencies(TestPatrolCountStudy patrol) # cli() runs `patrol study`
# The route replay: timeline, worked examples, GIS export.
patrol_add_test(TestEpisodeReplay LIBS patrol_core GDAL::GDAL)
patrol_add_test(TestReplayWorkedExamples LIBS patrol_core)
patrol_add_test(TestRouteExport LIBS patrol_core GDAL::GDAL)
patrol_add_test(TestStreetPath LIBS patrol_core)
patrol_add_test(TestStreetNameIndex LIBS patrol_core)
