cmake_minimum_required(VERSION 3.25)
project(DockSight VERSION 0.1.0 LANGUAGES CXX)

option(DOCKSIGHT_UI "Build the Qt Widgets / VTK operator console" ON)
option(DOCKSIGHT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DOCKSIGHT_BENCHMARKS "Build the Google Benchmark programs" ON)
option(DOCKSIGHT_PLUGIN_ARAVIS "Build the Aravis (GenICam) camera source plugin" ON)
# Hot pixel kernels compiled for AVX2 and the x86-64 baseline, one picked at load time. OFF
# builds the baseline alone (the sanitizer build in scripts/test.sh, so that CI tests both).
option(DOCKSIGHT_CPU_DISPATCH "Compile hot pixel kernels per instruction set, chosen at load time" ON)
# A libFuzzer build (clang only): core and one fuzz program per parser in tests/fuzz, nothing
# else. scripts/test.sh builds it third and runs every program for a bounded time.
option(DOCKSIGHT_FUZZ "Build core and the libFuzzer targets of its parsers (clang)" OFF)
if(DOCKSIGHT_FUZZ)
  set(DOCKSIGHT_UI OFF)
  set(DOCKSIGHT_BENCHMARKS OFF)
  set(DOCKSIGHT_CPU_DISPATCH OFF)
  set(DOCKSIGHT_SANITIZE OFF)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(DockSightWarnings)
include(DockSightPlugin)

# Everything lands in build/bin and build/bin/../lib/docksight/plugins so that the
# registry finds plugins at a path fixed relative to the executable.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(DOCKSIGHT_PLUGIN_SUBDIR "lib/docksight/plugins")
set(DOCKSIGHT_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/${DOCKSIGHT_PLUGIN_SUBDIR}")

if(DOCKSIGHT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DOCKSIGHT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DOCKSIGHT_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage feedback for everything the parsers call in core; the fuzz programs link libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Test)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(DOCKSIGHT_UI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets OpenGL OpenGLWidgets Charts)
  find_package(VTK 9.1 REQUIRED COMPONENTS RenderingOpenGL2 RenderingCore FiltersSources
    InteractionStyle RenderingFreeType CommonCore CommonDataModel)
endif()
if(DOCKSIGHT_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

enable_testing()

add_subdirectory(core)
if(DOCKSIGHT_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(plugins)
if(DOCKSIGHT_UI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
add_subdirectory(tests)
