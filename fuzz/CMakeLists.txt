# libFuzzer targets for every reader of outside input (scripts/fuzz builds and runs them).
#
# A separate project, built with clang: the readers' own sources are compiled again here with
# coverage instrumentation, ASan and UBSan, and the rest comes from the release build's shared
# libraries (PATROL_RELEASE_DIR), so a fuzzing build costs a few units, not a second full build.
# The instrumented definitions in each executable take precedence over the libraries' copies.
cmake_minimum_required(VERSION 3.25)
project(PatrolFuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(PATROL_RELEASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../build/release" CACHE PATH "the release build whose libraries the targets link")
set(SRC "${CMAKE_CURRENT_SOURCE_DIR}/..")

find_program(PATROL_CCACHE ccache)
if(PATROL_CCACHE)
  # NOHASHDIR: the targets carry debug information, which would make every clone's folder a miss.
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${SRC} CCACHE_NOHASHDIR=1 CCACHE_SLOPPINESS=time_macros ${PATROL_CCACHE})
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Svg)
find_package(GDAL 3.6 CONFIG REQUIRED)
find_package(Torch REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

set(PATROL_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)

function(patrol_release_library name)
  add_library(${name} SHARED IMPORTED)
  set_target_properties(${name} PROPERTIES IMPORTED_LOCATION "${PATROL_RELEASE_DIR}/lib/lib${name}.so")
endfunction()
foreach(lib patrol_core patrol_render patrol_report patrol_widgets patrol_app)
  patrol_release_library(${lib})
endforeach()

# patrol_fuzz_target(NAME SOURCES <reader sources to instrument> LIBS <release libraries>)
function(patrol_fuzz_target name)
  cmake_parse_arguments(ARG "TORCH" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${PATROL_FUZZ_FLAGS} -Wno-unused-command-line-argument)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_definitions(${name} PRIVATE QT_NO_KEYWORDS PATROL_VERSION="fuzz")
  target_include_directories(${name} PRIVATE ${SRC}/core ${SRC}/core/learn ${SRC}/app ${SRC}/app/cli ${SRC}/app/report ${SRC}/widgets ${SRC}/fuzz)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Qt6::Core GDAL::GDAL Eigen3::Eigen)
  if(ARG_TORCH)
    # libtorch 1.13's headers do not compile as C++20 with clang 14 (c10::IValue in std::vector).
    set_target_properties(${name} PROPERTIES CXX_STANDARD 17)
    target_link_libraries(${name} PRIVATE ${TORCH_LIBRARIES})
  endif()
  set_target_properties(${name} PROPERTIES BUILD_RPATH "${PATROL_RELEASE_DIR}/lib")
endfunction()

patrol_fuzz_target(FuzzCellTable SOURCES ${SRC}/core/CellTable.cpp LIBS patrol_core)
patrol_fuzz_target(FuzzReferenceCells SOURCES ${SRC}/core/grid/ReferenceCellImport.cpp LIBS patrol_core)
patrol_fuzz_target(FuzzCheckpoint TORCH SOURCES ${SRC}/core/learn/Checkpoint.cpp LIBS patrol_core)
patrol_fuzz_target(FuzzStudioProject SOURCES ${SRC}/app/report/StudioProject.cpp LIBS patrol_report patrol_render patrol_core Qt6::Gui)
patrol_fuzz_target(FuzzCrimeCsv SOURCES ${SRC}/core/grid/GridBuilder.cpp LIBS patrol_core)
patrol_fuzz_target(FuzzConfigJson SOURCES ${SRC}/core/learn/LearnConfig.cpp ${SRC}/core/env/ScenarioConfig.cpp LIBS patrol_core)
patrol_fuzz_target(FuzzStartsJson TORCH SOURCES ${SRC}/app/cli/EvaluateCommand.cpp LIBS patrol_app patrol_report patrol_render patrol_widgets patrol_core Qt6::Widgets)
