# core/plan: near-optimal patrol walks and an upper bound on every coverage index.
target_sources(patrol_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/BoundRow.h
  ${CMAKE_CURRENT_LIST_DIR}/FeedbackPolicy.cpp ${CMAKE_CURRENT_LIST_DIR}/FeedbackPolicy.h
  ${CMAKE_CURRENT_LIST_DIR}/NgRouteBound.cpp ${CMAKE_CURRENT_LIST_DIR}/NgRouteBound.h
  ${CMAKE_CURRENT_LIST_DIR}/PatrolPlanner.cpp ${CMAKE_CURRENT_LIST_DIR}/PatrolPlanner.h
  ${CMAKE_CURRENT_LIST_DIR}/PlanConfig.cpp ${CMAKE_CURRENT_LIST_DIR}/PlanConfig.h
  ${CMAKE_CURRENT_LIST_DIR}/PlanInstance.cpp ${CMAKE_CURRENT_LIST_DIR}/PlanInstance.h
  ${CMAKE_CURRENT_LIST_DIR}/PlanMixture.cpp ${CMAKE_CURRENT_LIST_DIR}/PlanMixture.h
  ${CMAKE_CURRENT_LIST_DIR}/PlanResult.cpp ${CMAKE_CURRENT_LIST_DIR}/PlanResult.h
  ${CMAKE_CURRENT_LIST_DIR}/RandomisedPlanner.cpp ${CMAKE_CURRENT_LIST_DIR}/RandomisedPlanner.h
  ${CMAKE_CURRENT_LIST_DIR}/ScriptedPolicy.cpp ${CMAKE_CURRENT_LIST_DIR}/ScriptedPolicy.h
  ${CMAKE_CURRENT_LIST_DIR}/TeamOrienteeringSearch.cpp ${CMAKE_CURRENT_LIST_DIR}/TeamOrienteeringSearch.h
  ${CMAKE_CURRENT_LIST_DIR}/WalkDiversifier.cpp ${CMAKE_CURRENT_LIST_DIR}/WalkDiversifier.h
)
