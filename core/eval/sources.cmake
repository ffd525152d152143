# core/eval: comparison tables and the patrol-count study (issue 6, evaluation and comparison).
target_sources(patrol_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/ComparisonTable.cpp ${CMAKE_CURRENT_LIST_DIR}/ComparisonTable.h
  ${CMAKE_CURRENT_LIST_DIR}/PatrolCountStudy.cpp ${CMAKE_CURRENT_LIST_DIR}/PatrolCountStudy.h
)
