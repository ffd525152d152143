# Tests of core/grid (grid-rules.md); they write their own GDAL fixtures, so they link GDAL too.
patrol_add_test(TestGridMesa LIBS patrol_core GDAL::GDAL)
patrol_add_test(TestGridRules LIBS patrol_core GDAL::GDAL)
patrol_add_test(TestGridReference LIBS patrol_core)
patrol_add_test(TestGridJson LIBS patrol_core)
patrol_add_test(TestCrimeFilter LIBS patrol_core GDAL::GDAL)
patrol_add_test(TestBackgroundLayer LIBS patrol_core GDAL::GDAL)
# These run the `patrol` executable.
patrol_add_test(TestGridCli LIBS patrol_core GDAL::GDAL)
patrol_add_test(TestGridErrors LIBS patrol_core GDAL::GDAL)
add_dependencies(TestGridCli patrol)
add_dependencies(TestGridErrors patrol)
