target_sources(patrol_app PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/PlanBench.cpp ${CMAKE_CURRENT_LIST_DIR}/PlanBench.h
  ${CMAKE_CURRENT_LIST_DIR}/PlanCommand.cpp ${CMAKE_CURRENT_LIST_DIR}/PlanCommand.h
)
