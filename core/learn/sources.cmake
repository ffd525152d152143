# Learning core: networks, PPO variants, trainer, checkpoints.
# The units that include libtorch are one object library with a precompiled <torch/torch.h>; no
# header that leaves core/learn includes libtorch (TrainedPolicy keeps its network behind a pointer).
add_library(patrol_learn_torch OBJECT
  ${CMAKE_CURRENT_LIST_DIR}/ActorNetwork.cpp ${CMAKE_CURRENT_LIST_DIR}/ActorNetwork.h
  ${CMAKE_CURRENT_LIST_DIR}/CachingCpuAllocator.cpp ${CMAKE_CURRENT_LIST_DIR}/CachingCpuAllocator.h
  ${CMAKE_CURRENT_LIST_DIR}/Checkpoint.cpp ${CMAKE_CURRENT_LIST_DIR}/Checkpoint.h
  ${CMAKE_CURRENT_LIST_DIR}/CriticNetwork.cpp ${CMAKE_CURRENT_LIST_DIR}/CriticNetwork.h
  ${CMAKE_CURRENT_LIST_DIR}/Gae.cpp ${CMAKE_CURRENT_LIST_DIR}/Gae.h
  ${CMAKE_CURRENT_LIST_DIR}/GruSequence.cpp ${CMAKE_CURRENT_LIST_DIR}/GruSequence.h
  ${CMAKE_CURRENT_LIST_DIR}/JointObservation.cpp ${CMAKE_CURRENT_LIST_DIR}/JointObservation.h
  ${CMAKE_CURRENT_LIST_DIR}/NetworkInit.cpp ${CMAKE_CURRENT_LIST_DIR}/NetworkInit.h
  ${CMAKE_CURRENT_LIST_DIR}/PolicyModel.cpp ${CMAKE_CURRENT_LIST_DIR}/PolicyModel.h
  ${CMAKE_CURRENT_LIST_DIR}/QMixer.cpp ${CMAKE_CURRENT_LIST_DIR}/QMixer.h
  ${CMAKE_CURRENT_LIST_DIR}/QMixHead.cpp ${CMAKE_CURRENT_LIST_DIR}/QMixHead.h
  ${CMAKE_CURRENT_LIST_DIR}/RolloutCollector.cpp ${CMAKE_CURRENT_LIST_DIR}/RolloutCollector.h
  ${CMAKE_CURRENT_LIST_DIR}/TrainedPolicy.cpp ${CMAKE_CURRENT_LIST_DIR}/TrainedPolicy.h
  ${CMAKE_CURRENT_LIST_DIR}/Trainer.cpp ${CMAKE_CURRENT_LIST_DIR}/Trainer.h
  ${CMAKE_CURRENT_LIST_DIR}/PpoLoss.cpp ${CMAKE_CURRENT_LIST_DIR}/PpoLoss.h
  ${CMAKE_CURRENT_LIST_DIR}/PpoUpdate.cpp ${CMAKE_CURRENT_LIST_DIR}/PpoUpdate.h
  ${CMAKE_CURRENT_LIST_DIR}/GemmBenchmark.cpp ${CMAKE_CURRENT_LIST_DIR}/GemmBenchmark.h
)
# No QObject in these units: no moc run, and no moc unit that would load the large header.
set_target_properties(patrol_learn_torch PROPERTIES POSITION_INDEPENDENT_CODE ON AUTOMOC OFF)
target_include_directories(patrol_learn_torch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(patrol_learn_torch PRIVATE patrol_options Qt6::Core Eigen3::Eigen ${TORCH_LIBRARIES})
target_precompile_headers(patrol_learn_torch PRIVATE <torch/torch.h>)
patrol_ccache_pch(patrol_learn_torch)
# The fused QMIX kernels branch on floats: without trapping maths GCC turns those branches into
# vector selects (no code reads the floating-point exception flags). Compiled alone, as its options
# differ from the precompiled header's.
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/QMixHead.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-trapping-math" PATROL_SKIP_UNITY ON SKIP_PRECOMPILE_HEADERS ON)
# The units share most of their template instantiations: a few combined units compile them once.
patrol_unity_build(patrol_learn_torch BATCH_SIZE 5)
target_sources(patrol_core PRIVATE $<TARGET_OBJECTS:patrol_learn_torch>)

target_sources(patrol_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/LearnConfig.cpp ${CMAKE_CURRENT_LIST_DIR}/LearnConfig.h
  ${CMAKE_CURRENT_LIST_DIR}/ModelShape.h
  ${CMAKE_CURRENT_LIST_DIR}/ActionSampling.cpp ${CMAKE_CURRENT_LIST_DIR}/ActionSampling.h
  ${CMAKE_CURRENT_LIST_DIR}/PolicyEvaluation.cpp ${CMAKE_CURRENT_LIST_DIR}/PolicyEvaluation.h
  ${CMAKE_CURRENT_LIST_DIR}/TrainingRecords.cpp ${CMAKE_CURRENT_LIST_DIR}/TrainingRecords.h
  ${CMAKE_CURRENT_LIST_DIR}/RunSummary.cpp ${CMAKE_CURRENT_LIST_DIR}/RunSummary.h
  ${CMAKE_CURRENT_LIST_DIR}/RunFolder.cpp ${CMAKE_CURRENT_LIST_DIR}/RunFolder.h
  ${CMAKE_CURRENT_LIST_DIR}/TrainerArguments.cpp ${CMAKE_CURRENT_LIST_DIR}/TrainerArguments.h
  ${CMAKE_CURRENT_LIST_DIR}/UpdateCost.cpp ${CMAKE_CURRENT_LIST_DIR}/UpdateCost.h
  ${CMAKE_CURRENT_LIST_DIR}/MinibatchLayout.cpp ${CMAKE_CURRENT_LIST_DIR}/MinibatchLayout.h
)
