# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.22)
project(Palpate VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_AUTOMOC ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PALPATE_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI turns this on)" OFF)
option(PALPATE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PALPATE_FUZZERS "Build libFuzzer harnesses (needs clang)" OFF)
option(PALPATE_BUILD_TESTS "Build the QtTest suite and palpate-bench" ON)

include(cmake/PalpateWarnings.cmake)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent Test)
find_package(glm REQUIRED)
find_package(ZLIB REQUIRED)
find_package(DCMTK REQUIRED CONFIG)
include(cmake/PalpateFindLibraries.cmake)

add_subdirectory(core)
if(PALPATE_FUZZERS)
  add_subdirectory(fuzz)
  return()
endif()
add_subdirectory(render)
add_subdirectory(ui)
add_subdirectory(app)

if(PALPATE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
