# core/report: the content of the studio's report: no Gui, no layout.
target_sources(patrol_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/ReportBuilder.cpp ${CMAKE_CURRENT_LIST_DIR}/ReportBuilder.h
  ${CMAKE_CURRENT_LIST_DIR}/ReportContent.cpp ${CMAKE_CURRENT_LIST_DIR}/ReportContent.h
  ${CMAKE_CURRENT_LIST_DIR}/StreetNameIndex.cpp ${CMAKE_CURRENT_LIST_DIR}/StreetNameIndex.h
)
