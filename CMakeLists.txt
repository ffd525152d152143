cmake_minimum_required(VERSION 3.25)
project(PatrolStudio VERSION 0.1.0 DESCRIPTION "Cooperative patrol routing studio" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# ccache, when installed, caches every compile; BASEDIR makes its hits independent of the clone's
# folder, NOHASHDIR does the same for units with debug information (the asan and tsan presets:
# their debug information then names the folder of the clone that compiled them first), and the
# sloppiness lets it cache the units that use a precompiled header.
find_program(PATROL_CCACHE ccache)
if(PATROL_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${PATROL_CCACHE})
endif()
function(patrol_ccache_pch target)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -fpch-preprocess)
  endif()
endfunction()

include(GNUInstallDirs)
include(cmake/UnityBuild.cmake)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Concurrent PrintSupport Svg Test LinguistTools)
find_package(Torch REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GDAL 3.6 CONFIG REQUIRED)
find_package(QCustomPlotQt6 REQUIRED)

# Qt Test compiles each test's source and build folders into every unit that links it (for
# QFINDTESTDATA, which these tests do not use; they read TestPaths.h): absolute paths that would make
# every test unit a compiler-cache miss in another clone.
get_target_property(PATROL_QTTEST_DEFINITIONS Qt6::Test INTERFACE_COMPILE_DEFINITIONS)
list(FILTER PATROL_QTTEST_DEFINITIONS EXCLUDE REGEX "^QT_TESTCASE_")
set_target_properties(Qt6::Test PROPERTIES INTERFACE_COMPILE_DEFINITIONS "${PATROL_QTTEST_DEFINITIONS}")

qt_standard_project_setup()

# Options shared by every target of the project (linked, never set directory-wide).
add_library(patrol_options INTERFACE)
target_compile_definitions(patrol_options INTERFACE
  QT_NO_KEYWORDS
  PATROL_VERSION="${PROJECT_VERSION}")
target_compile_features(patrol_options INTERFACE cxx_std_20)

enable_testing()

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(app)
add_subdirectory(translations)
add_subdirectory(resources)
add_subdirectory(tests)
include(cmake/Packaging.cmake)
