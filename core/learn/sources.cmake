# Learning core (issue 4): networks, PPO variants, trainer, checkpoints.
target_sources(patrol_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/ActorNetwork.cpp ${CMAKE_CURRENT_LIST_DIR}/ActorNetwork.h
  ${CMAKE_CURRENT_LIST_DIR}/CriticNetwork.cpp ${CMAKE_CURRENT_LIST_DIR}/CriticNetwork.h
  ${CMAKE_CURRENT_LIST_DIR}/Gae.cpp ${CMAKE_CURRENT_LIST_DIR}/Gae.h
  ${CMAKE_CURRENT_LIST_DIR}/JointObservation.cpp ${CMAKE_CURRENT_LIST_DIR}/JointObservation.h
  ${CMAKE_CURRENT_LIST_DIR}/LearnConfig.cpp ${CMAKE_CURRENT_LIST_DIR}/LearnConfig.h
  ${CMAKE_CURRENT_LIST_DIR}/NetworkInit.cpp ${CMAKE_CURRENT_LIST_DIR}/NetworkInit.h
  ${CMAKE_CURRENT_LIST_DIR}/PolicyModel.cpp ${CMAKE_CURRENT_LIST_DIR}/PolicyModel.h
  ${CMAKE_CURRENT_LIST_DIR}/QMixer.cpp ${CMAKE_CURRENT_LIST_DIR}/QMixer.h
  ${CMAKE_CURRENT_LIST_DIR}/ActionSampling.cpp ${CMAKE_CURRENT_LIST_DIR}/ActionSampling.h
  ${CMAKE_CURRENT_LIST_DIR}/Checkpoint.cpp ${CMAKE_CURRENT_LIST_DIR}/Checkpoint.h
  ${CMAKE_CURRENT_LIST_DIR}/PolicyEvaluation.cpp ${CMAKE_CURRENT_LIST_DIR}/PolicyEvaluation.h
  ${CMAKE_CURRENT_LIST_DIR}/RolloutCollector.cpp ${CMAKE_CURRENT_LIST_DIR}/RolloutCollector.h
  ${CMAKE_CURRENT_LIST_DIR}/TrainedPolicy.cpp ${CMAKE_CURRENT_LIST_DIR}/TrainedPolicy.h
  ${CMAKE_CURRENT_LIST_DIR}/Trainer.cpp ${CMAKE_CURRENT_LIST_DIR}/Trainer.h
  ${CMAKE_CURRENT_LIST_DIR}/TrainingRecords.cpp ${CMAKE_CURRENT_LIST_DIR}/TrainingRecords.h
  ${CMAKE_CURRENT_LIST_DIR}/RunSummary.cpp ${CMAKE_CURRENT_LIST_DIR}/RunSummary.h
  ${CMAKE_CURRENT_LIST_DIR}/UpdateCost.cpp ${CMAKE_CURRENT_LIST_DIR}/UpdateCost.h
)
