cmake_minimum_required(VERSION 3.21)
# C is enabled because VTK's config needs MPI::MPI_C (docs/design.md §8).
project(rinscal VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries also go into the window's module (app/gui).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(RINSCAL_QT_MAJOR 5 CACHE STRING "Qt major version (5 or 6)")
set_property(CACHE RINSCAL_QT_MAJOR PROPERTY STRINGS 5 6)
# Debian ships Qwt and VTK's Qt module for Qt 5 only (docs/design.md §8), so the GUI
# defaults to on with Qt 5 and off with Qt 6.
if(RINSCAL_QT_MAJOR EQUAL 5)
  set(_gui_default ON)
else()
  set(_gui_default OFF)
endif()
option(RINSCAL_BUILD_GUI "Build ui/ and the rinscal executable (needs Qwt and VTK)" ${_gui_default})
option(RINSCAL_WERROR "Treat warnings as errors" OFF)
option(BUILD_TESTING "Build the tests" ON)
option(RINSCAL_BUILD_BENCH "Build the benchmarks" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Sanitizers for the whole build (scripts/check-sanitizers.sh): "address;undefined" or "thread".
set(RINSCAL_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address;undefined or thread")
if(RINSCAL_SANITIZE)
  string(REPLACE ";" "," _sanitizers "${RINSCAL_SANITIZE}")
  add_compile_options(-fsanitize=${_sanitizers} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${_sanitizers})
  if("undefined" IN_LIST RINSCAL_SANITIZE)
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()
# libFuzzer targets (scripts/check-fuzz.sh; needs clang): the libraries get
# the coverage instrumentation, the targets in tests/fuzz the fuzzer main.
option(RINSCAL_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(RINSCAL_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/RinscalWarnings.cmake)
include(cmake/RinscalVersion.cmake)
include(cmake/RinscalLayers.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(ZLIB REQUIRED)

set(QT_NS Qt${RINSCAL_QT_MAJOR})
set(_qt_components Core Sql)
if(RINSCAL_BUILD_GUI)
  list(APPEND _qt_components Gui Widgets Svg PrintSupport OpenGL SerialPort Network Test LinguistTools)
elseif(BUILD_TESTING)
  list(APPEND _qt_components Test)
endif()
if(RINSCAL_QT_MAJOR EQUAL 5)
  find_package(Qt5 5.15 REQUIRED COMPONENTS ${_qt_components})
else()
  find_package(Qt6 6.2 REQUIRED COMPONENTS ${_qt_components})
endif()
set(CMAKE_AUTOMOC OFF)

add_subdirectory(core)
add_subdirectory(db)
if(RINSCAL_BUILD_GUI)
  # Found here: the report names its version (library_versions.cpp) without linking it.
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonColor CommonComputationalGeometry
    FiltersSources FiltersCore RenderingCore RenderingOpenGL2 RenderingFreeType
    RenderingAnnotation InteractionStyle GUISupportQt IOImage)
  add_subdirectory(device)
  add_subdirectory(report)
  add_subdirectory(ui)
  add_subdirectory(app)
  add_subdirectory(installer)
endif()

rinscal_check_layers()

if(RINSCAL_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
