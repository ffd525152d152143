# The studio's main window and its parts (app/studio).
target_sources(patrol_app PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/AddZoneCommand.cpp ${CMAKE_CURRENT_LIST_DIR}/AddZoneCommand.h
  ${CMAKE_CURRENT_LIST_DIR}/CsvImportDialog.cpp ${CMAKE_CURRENT_LIST_DIR}/CsvImportDialog.h
  ${CMAKE_CURRENT_LIST_DIR}/FileDialogFolder.cpp ${CMAKE_CURRENT_LIST_DIR}/FileDialogFolder.h
  ${CMAKE_CURRENT_LIST_DIR}/OpenLayerDialog.cpp ${CMAKE_CURRENT_LIST_DIR}/OpenLayerDialog.h
  ${CMAKE_CURRENT_LIST_DIR}/RandomisedPlannerControls.cpp ${CMAKE_CURRENT_LIST_DIR}/RandomisedPlannerControls.h
  ${CMAKE_CURRENT_LIST_DIR}/RoadTypesDialog.cpp ${CMAKE_CURRENT_LIST_DIR}/RoadTypesDialog.h
  ${CMAKE_CURRENT_LIST_DIR}/GridBuildTask.cpp ${CMAKE_CURRENT_LIST_DIR}/GridBuildTask.h
  ${CMAKE_CURRENT_LIST_DIR}/StudioTask.cpp ${CMAKE_CURRENT_LIST_DIR}/StudioTask.h
  ${CMAKE_CURRENT_LIST_DIR}/LayersDock.cpp ${CMAKE_CURRENT_LIST_DIR}/LayersDock.h
  ${CMAKE_CURRENT_LIST_DIR}/HelpWindow.cpp ${CMAKE_CURRENT_LIST_DIR}/HelpWindow.h
  ${CMAKE_CURRENT_LIST_DIR}/RemoveZoneCommand.cpp ${CMAKE_CURRENT_LIST_DIR}/RemoveZoneCommand.h
  ${CMAKE_CURRENT_LIST_DIR}/ReplaceZoneCommand.cpp ${CMAKE_CURRENT_LIST_DIR}/ReplaceZoneCommand.h
  ${CMAKE_CURRENT_LIST_DIR}/ScenarioDock.cpp ${CMAKE_CURRENT_LIST_DIR}/ScenarioDock.h
  ${CMAKE_CURRENT_LIST_DIR}/BoundTableModel.cpp ${CMAKE_CURRENT_LIST_DIR}/BoundTableModel.h
  ${CMAKE_CURRENT_LIST_DIR}/ComparisonTableModel.cpp ${CMAKE_CURRENT_LIST_DIR}/ComparisonTableModel.h
  ${CMAKE_CURRENT_LIST_DIR}/EvaluationDock.cpp ${CMAKE_CURRENT_LIST_DIR}/EvaluationDock.h
  ${CMAKE_CURRENT_LIST_DIR}/AuditDock.cpp ${CMAKE_CURRENT_LIST_DIR}/AuditDock.h
  ${CMAKE_CURRENT_LIST_DIR}/QCustomPlotSupport.h
  ${CMAKE_CURRENT_LIST_DIR}/CrimeFilterPanel.cpp ${CMAKE_CURRENT_LIST_DIR}/CrimeFilterPanel.h
  ${CMAKE_CURRENT_LIST_DIR}/ZoneImportDialog.cpp ${CMAKE_CURRENT_LIST_DIR}/ZoneImportDialog.h
  ${CMAKE_CURRENT_LIST_DIR}/PreferencesDialog.cpp ${CMAKE_CURRENT_LIST_DIR}/PreferencesDialog.h
  ${CMAKE_CURRENT_LIST_DIR}/StudyDock.cpp ${CMAKE_CURRENT_LIST_DIR}/StudyDock.h
  ${CMAKE_CURRENT_LIST_DIR}/ReplayDock.cpp ${CMAKE_CURRENT_LIST_DIR}/ReplayDock.h
  ${CMAKE_CURRENT_LIST_DIR}/ObservationBoxWidget.cpp ${CMAKE_CURRENT_LIST_DIR}/ObservationBoxWidget.h
  ${CMAKE_CURRENT_LIST_DIR}/RunController.cpp ${CMAKE_CURRENT_LIST_DIR}/RunController.h
  ${CMAKE_CURRENT_LIST_DIR}/RunListModel.cpp ${CMAKE_CURRENT_LIST_DIR}/RunListModel.h
  ${CMAKE_CURRENT_LIST_DIR}/RunsDock.cpp ${CMAKE_CURRENT_LIST_DIR}/RunsDock.h
  ${CMAKE_CURRENT_LIST_DIR}/SyntheticCityDialog.cpp ${CMAKE_CURRENT_LIST_DIR}/SyntheticCityDialog.h
  ${CMAKE_CURRENT_LIST_DIR}/SyntheticCityPreview.cpp ${CMAKE_CURRENT_LIST_DIR}/SyntheticCityPreview.h
  ${CMAKE_CURRENT_LIST_DIR}/TeachingDock.cpp ${CMAKE_CURRENT_LIST_DIR}/TeachingDock.h
  ${CMAKE_CURRENT_LIST_DIR}/TeachingLesson.cpp ${CMAKE_CURRENT_LIST_DIR}/TeachingLesson.h
  ${CMAKE_CURRENT_LIST_DIR}/WindowPlacement.cpp ${CMAKE_CURRENT_LIST_DIR}/WindowPlacement.h
  ${CMAKE_CURRENT_LIST_DIR}/TeachingStep.h
  ${CMAKE_CURRENT_LIST_DIR}/TrainingDock.cpp ${CMAKE_CURRENT_LIST_DIR}/TrainingDock.h
  ${CMAKE_CURRENT_LIST_DIR}/TrainingTask.cpp ${CMAKE_CURRENT_LIST_DIR}/TrainingTask.h
  ${CMAKE_CURRENT_LIST_DIR}/StatisticsDock.cpp ${CMAKE_CURRENT_LIST_DIR}/StatisticsDock.h
  ${CMAKE_CURRENT_LIST_DIR}/ReportTask.cpp ${CMAKE_CURRENT_LIST_DIR}/ReportTask.h
  ${CMAKE_CURRENT_LIST_DIR}/ZoneListModel.cpp ${CMAKE_CURRENT_LIST_DIR}/ZoneListModel.h
  ${CMAKE_CURRENT_LIST_DIR}/ZoneEditor.cpp ${CMAKE_CURRENT_LIST_DIR}/ZoneEditor.h
  ${CMAKE_CURRENT_LIST_DIR}/StudioSession.cpp ${CMAKE_CURRENT_LIST_DIR}/StudioSession.h
  ${CMAKE_CURRENT_LIST_DIR}/StudioStatusBar.cpp ${CMAKE_CURRENT_LIST_DIR}/StudioStatusBar.h
  ${CMAKE_CURRENT_LIST_DIR}/StudioActions.cpp ${CMAKE_CURRENT_LIST_DIR}/StudioActions.h
  ${CMAKE_CURRENT_LIST_DIR}/DataImporter.cpp ${CMAKE_CURRENT_LIST_DIR}/DataImporter.h
  ${CMAKE_CURRENT_LIST_DIR}/ReportRequestFactory.cpp ${CMAKE_CURRENT_LIST_DIR}/ReportRequestFactory.h
)
