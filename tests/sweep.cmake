# Sweeps (core/sweep, patrol sweep): the folder model in process, then a real Slurm cluster.
patrol_add_test(TestSweepSpec LIBS patrol_core)
patrol_add_test(TestSweepRun LIBS patrol_core)
patrol_test_timeout(300 TestSweepRun)
patrol_add_test(TestSlurmSweep LIBS Qt6::Core)
add_dependencies(TestSlurmSweep patrol)
# It starts slurmctld, slurmd and munged and trains on both cores; on a loaded machine one of its
# functions can pass Qt Test's 5-minute default.
patrol_test_timeout(900 TestSlurmSweep)
math(EXPR slurm_function_ms "600000 * ${PATROL_TEST_TIMEOUT_SCALE}")
set_tests_properties(TestSlurmSweep PROPERTIES RUN_SERIAL TRUE
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=${slurm_function_ms}")
