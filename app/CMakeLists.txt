include(report/report.cmake)

# patrol_app: the main window and the CLI, as a library; the executables are thin mains.
add_library(patrol_app SHARED
  cli/BenchCommand.cpp cli/BenchCommand.h
  cli/CliCommand.h
  cli/CliCommands.cpp cli/CliCommands.h
  cli/CliMain.cpp
  cli/MapBench.cpp cli/MapBench.h
  cli/ProgressBar.h
  studio/MainWindow.cpp studio/MainWindow.h
  studio/StudioMain.cpp studio/StudioMain.h
)
# Each area adds its own sources here, so parallel work does not edit one list.
include(cli/grid.cmake OPTIONAL)
include(cli/env.cmake OPTIONAL)
include(cli/learn.cmake OPTIONAL)
include(cli/synth.cmake OPTIONAL)
include(cli/study.cmake OPTIONAL)
include(cli/report.cmake OPTIONAL)
include(cli/plan.cmake OPTIONAL)
include(cli/audit.cmake OPTIONAL)
include(studio/studio.cmake OPTIONAL)
patrol_unity_build(patrol_app BATCH_SIZE 8)
target_include_directories(patrol_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(patrol_app PUBLIC patrol_options patrol_core patrol_render patrol_report patrol_widgets Qt6::Widgets Qt6::Concurrent)
# Every unit of the studio parses Qt Widgets, most of them QCustomPlot too: once, precompiled.
target_precompile_headers(patrol_app PRIVATE <QtWidgets/QtWidgets> <QtConcurrent/QtConcurrent>
                          "${CMAKE_CURRENT_SOURCE_DIR}/studio/QCustomPlotSupport.h")
patrol_ccache_pch(patrol_app)

qt_add_executable(patrol main_cli.cpp)
target_link_libraries(patrol PRIVATE patrol_app)
set_target_properties(patrol PROPERTIES WIN32_EXECUTABLE OFF MACOSX_BUNDLE OFF)

qt_add_executable(patrol-studio main_studio.cpp)
target_link_libraries(patrol-studio PRIVATE patrol_app)
set_target_properties(patrol-studio PROPERTIES WIN32_EXECUTABLE ON MACOSX_BUNDLE OFF)
