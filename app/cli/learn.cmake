# `patrol train`, `patrol bench train` and `patrol bench gemm`.
target_sources(patrol_app PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/GemmBench.cpp ${CMAKE_CURRENT_LIST_DIR}/GemmBench.h
  ${CMAKE_CURRENT_LIST_DIR}/TrainBench.cpp ${CMAKE_CURRENT_LIST_DIR}/TrainBench.h
  ${CMAKE_CURRENT_LIST_DIR}/TrainCommand.cpp ${CMAKE_CURRENT_LIST_DIR}/TrainCommand.h
  ${CMAKE_CURRENT_LIST_DIR}/StopSignals.cpp ${CMAKE_CURRENT_LIST_DIR}/StopSignals.h
  ${CMAKE_CURRENT_LIST_DIR}/SweepCommand.cpp ${CMAKE_CURRENT_LIST_DIR}/SweepCommand.h
)
