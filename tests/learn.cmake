# Learning core tests; those of the networks and checkpoints use libtorch themselves.
patrol_add_test(TestGae LIBS patrol_core ${TORCH_LIBRARIES})
patrol_add_test(TestMixer LIBS patrol_core ${TORCH_LIBRARIES})
patrol_add_test(TestGruSequence LIBS patrol_core ${TORCH_LIBRARIES})
patrol_add_test(TestCachingCpuAllocator LIBS patrol_core ${TORCH_LIBRARIES})
patrol_add_test(TestPpoUpdate LIBS patrol_core ${TORCH_LIBRARIES})
patrol_add_test(TestUpdateCost LIBS patrol_core)
patrol_add_test(TestLearnPolicy LIBS patrol_core ${TORCH_LIBRARIES})
patrol_add_test(TestCheckpoint LIBS patrol_core ${TORCH_LIBRARIES})
patrol_add_test(TestTrainer LIBS patrol_core)
patrol_test_timeout(600 TestTrainer)
patrol_test_timeout(300 TestCheckpoint)
patrol_add_test(TestTrainCli LIBS patrol_core)
patrol_test_timeout(600 TestTrainCli) # under a sanitiser its stray-cell refusals alone take minutes
add_dependencies(TestTrainCli patrol) # runs `patrol train` and `patrol evaluate --best`
