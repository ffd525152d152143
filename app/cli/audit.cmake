target_sources(patrol_app PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/AuditCommand.cpp ${CMAKE_CURRENT_LIST_DIR}/AuditCommand.h
)
