target_sources(patrol_app PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/EnvBench.cpp ${CMAKE_CURRENT_LIST_DIR}/EnvBench.h
  ${CMAKE_CURRENT_LIST_DIR}/EvaluateCommand.cpp ${CMAKE_CURRENT_LIST_DIR}/EvaluateCommand.h
  ${CMAKE_CURRENT_LIST_DIR}/TraceCommand.cpp ${CMAKE_CURRENT_LIST_DIR}/TraceCommand.h
)
