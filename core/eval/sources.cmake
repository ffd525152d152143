# core/eval: comparison tables and the patrol-count study.
target_sources(patrol_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/ComparisonTable.cpp ${CMAKE_CURRENT_LIST_DIR}/ComparisonTable.h
  ${CMAKE_CURRENT_LIST_DIR}/PatrolCountStudy.cpp ${CMAKE_CURRENT_LIST_DIR}/PatrolCountStudy.h
)
# core/eval: the route replay and its GIS export.
target_sources(patrol_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/EpisodeReplay.cpp ${CMAKE_CURRENT_LIST_DIR}/EpisodeReplay.h
  ${CMAKE_CURRENT_LIST_DIR}/RouteExport.cpp ${CMAKE_CURRENT_LIST_DIR}/RouteExport.h
  ${CMAKE_CURRENT_LIST_DIR}/StreetPath.cpp ${CMAKE_CURRENT_LIST_DIR}/StreetPath.h
)
# The policy rules of model-spec §5 and §6.1, for every place that runs a policy.
target_sources(patrol_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/PolicyChoice.cpp ${CMAKE_CURRENT_LIST_DIR}/PolicyChoice.h
  ${CMAKE_CURRENT_LIST_DIR}/PolicySpec.cpp ${CMAKE_CURRENT_LIST_DIR}/PolicySpec.h
)
