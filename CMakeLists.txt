cmake_minimum_required(VERSION 3.25)
project(PatrolStudio VERSION 0.1.0 DESCRIPTION "Cooperative patrol routing studio" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Concurrent PrintSupport Svg Test LinguistTools)
find_package(Torch REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GDAL 3.6 CONFIG REQUIRED)
find_package(QCustomPlotQt6 REQUIRED)

qt_standard_project_setup()

# Options shared by every target of the project (linked, never set directory-wide).
add_library(patrol_options INTERFACE)
target_compile_definitions(patrol_options INTERFACE
  QT_NO_KEYWORDS
  PATROL_VERSION="${PROJECT_VERSION}"
  PATROL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_features(patrol_options INTERFACE cxx_std_20)

enable_testing()

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(app)
add_subdirectory(translations)
add_subdirectory(tests)
