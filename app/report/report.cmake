# patrol_report: the report's PDF and HTML writers, its figures and the project file it reads;
# Qt Gui and Svg, no widgets. Linked by the CLI (`patrol report`) and the studio.
add_library(patrol_report SHARED
  ${CMAKE_CURRENT_LIST_DIR}/AuditTableRows.cpp ${CMAKE_CURRENT_LIST_DIR}/AuditTableRows.h
  ${CMAKE_CURRENT_LIST_DIR}/ReportChart.cpp ${CMAKE_CURRENT_LIST_DIR}/ReportChart.h
  ${CMAKE_CURRENT_LIST_DIR}/ReportJob.cpp ${CMAKE_CURRENT_LIST_DIR}/ReportJob.h
  ${CMAKE_CURRENT_LIST_DIR}/ReportWriter.cpp ${CMAKE_CURRENT_LIST_DIR}/ReportWriter.h
  ${CMAKE_CURRENT_LIST_DIR}/StudioProject.cpp ${CMAKE_CURRENT_LIST_DIR}/StudioProject.h
  ${CMAKE_CURRENT_LIST_DIR}/TrainingCurves.cpp ${CMAKE_CURRENT_LIST_DIR}/TrainingCurves.h
)
patrol_unity_build(patrol_report)
target_include_directories(patrol_report PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(patrol_report PUBLIC patrol_options patrol_core patrol_render Qt6::Gui Qt6::Svg)
