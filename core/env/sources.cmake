target_sources(patrol_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/BatchedPatrolEnv.cpp ${CMAKE_CURRENT_LIST_DIR}/BatchedPatrolEnv.h
  ${CMAKE_CURRENT_LIST_DIR}/EpisodeSeed.h
  ${CMAKE_CURRENT_LIST_DIR}/GreedyPolicy.cpp ${CMAKE_CURRENT_LIST_DIR}/GreedyPolicy.h
  ${CMAKE_CURRENT_LIST_DIR}/PatrolGraph.cpp ${CMAKE_CURRENT_LIST_DIR}/PatrolGraph.h
  ${CMAKE_CURRENT_LIST_DIR}/PatrolPolicy.cpp ${CMAKE_CURRENT_LIST_DIR}/PatrolPolicy.h
  ${CMAKE_CURRENT_LIST_DIR}/RandomPolicy.cpp ${CMAKE_CURRENT_LIST_DIR}/RandomPolicy.h
  ${CMAKE_CURRENT_LIST_DIR}/ScenarioConfig.cpp ${CMAKE_CURRENT_LIST_DIR}/ScenarioConfig.h
)
target_sources(patrol_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/CoverageMetrics.cpp ${CMAKE_CURRENT_LIST_DIR}/CoverageMetrics.h
  ${CMAKE_CURRENT_LIST_DIR}/EvaluationRunner.cpp ${CMAKE_CURRENT_LIST_DIR}/EvaluationRunner.h
)
