# core/audit: over-policing and predictability of recorded patrols, areas, the feedback loop.
target_sources(patrol_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/AreaLayer.cpp ${CMAKE_CURRENT_LIST_DIR}/AreaLayer.h
  ${CMAKE_CURRENT_LIST_DIR}/AuditMetrics.cpp ${CMAKE_CURRENT_LIST_DIR}/AuditMetrics.h
  ${CMAKE_CURRENT_LIST_DIR}/FeedbackLoop.cpp ${CMAKE_CURRENT_LIST_DIR}/FeedbackLoop.h
  ${CMAKE_CURRENT_LIST_DIR}/PolicyAudit.cpp ${CMAKE_CURRENT_LIST_DIR}/PolicyAudit.h
  ${CMAKE_CURRENT_LIST_DIR}/TradeOffPoint.cpp ${CMAKE_CURRENT_LIST_DIR}/TradeOffPoint.h
)
