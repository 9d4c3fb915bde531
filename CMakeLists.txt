# fuzzyface: fuzzy facial-expression analysis and synthesis for ECAs.
# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.18)
project(fuzzyface VERSION 0.1.0 LANGUAGES C
        DESCRIPTION "Fuzzy facial-expression analysis and synthesis (Greta complex expressions)")

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FFACE_WERROR   "Treat warnings as errors" OFF)
option(FFACE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FFACE_FUZZ     "Build libFuzzer harnesses (needs clang)" OFF)
option(FFACE_COVERAGE "Build with gcov instrumentation; the 'coverage' target reports with gcovr" OFF)
option(FFACE_OPENMP   "Use OpenMP for large matrices and batches" ON)
option(FFACE_TESTS    "Build the tests" ON)
option(FFACE_BENCH    "Build the benchmarks" ON)
option(FFACE_BUILD_ANIM   "Build fuzzyface-anim, the APML animation pipeline (espeak-ng, libsndfile)" ON)
option(FFACE_BUILD_RENDER "Build fuzzyface-render, the face renderer (cairo)" ON)
option(FFACE_BUILD_TOOLS  "Build the fuzzyface command (jansson; needs anim and render)" ON)
if(FFACE_BUILD_TOOLS AND NOT (FFACE_BUILD_ANIM AND FFACE_BUILD_RENDER))
  message(FATAL_ERROR "FFACE_BUILD_TOOLS needs FFACE_BUILD_ANIM and FFACE_BUILD_RENDER (the command animates and renders)")
endif()
option(FFACE_TOOL_STATIC_DEPS "Link the fuzzyface command against the static archives of GSL, jansson and libxml2 \
(with its zlib and liblzma; ICU loaded when first used) when they are installed: a shorter start-up" ON)
option(FFACE_PYTHON   "Build the Python bindings (shared libfuzzyface, Debian's python3-cffi and python3-numpy)" ON)
set(FFACE_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The python3 of the bindings (Debian's, not the first on PATH)")

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
find_package(GSL REQUIRED)
find_package(LibXml2 REQUIRED)
if(FFACE_BUILD_TOOLS)
  pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET GLOBAL jansson)
endif()
if(FFACE_OPENMP)
  find_package(OpenMP COMPONENTS C)
endif()

# Flags shared by every target of the project.
add_library(fface_flags INTERFACE)
target_compile_options(fface_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes
                       -Wmissing-prototypes -Wcast-qual -Wformat=2 $<$<BOOL:${FFACE_WERROR}>:-Werror>)
target_compile_definitions(fface_flags INTERFACE _POSIX_C_SOURCE=200809L)
if(FFACE_SANITIZE)
  target_compile_options(fface_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(fface_flags INTERFACE -fsanitize=address,undefined)
endif()
if(FFACE_FUZZ)
  # every UBSan report is fatal, so that libFuzzer keeps the input (as ASan's reports are)
  target_compile_options(fface_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(fface_flags INTERFACE -fsanitize=address,undefined)
endif()
if(FFACE_COVERAGE)
  # -O0 so that lines and branches map to the source; --coverage = -fprofile-arcs -ftest-coverage
  target_compile_options(fface_flags INTERFACE --coverage -O0)
  target_link_options(fface_flags INTERFACE --coverage)
endif()

set(FFACE_DATADIR_BUILD "${PROJECT_SOURCE_DIR}")
set(FFACE_DATADIR_INSTALL "${CMAKE_INSTALL_FULL_DATADIR}/fuzzyface")

add_subdirectory(libfuzzyface)
if(FFACE_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
include(cmake/python.cmake)
if(FFACE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
include(cmake/coverage.cmake)

install(DIRECTORY rules/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fuzzyface/rules FILES_MATCHING PATTERN "*.fll" PATTERN "*.md")
install(DIRECTORY datasets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fuzzyface/datasets)
