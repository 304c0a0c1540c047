cmake_minimum_required(VERSION 3.25)
project(occsim VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the physics is run thousands of times in sweeps.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(OCCSIM_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ON)
# Checked build (scripts/sanitize.sh, scripts/fuzz.sh): the whole program and test suite with
# AddressSanitizer (with leak checking) and UndefinedBehaviorSanitizer. With clang the parsers'
# fuzz targets in fuzz/ are built too, and the code they reach carries libFuzzer's coverage
# instrumentation (OCCSIM_FUZZ_COVERAGE: the input readers only; on the physics it would double
# the sanitized test suite's time).
option(OCCSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(OCCSIM_FUZZ OFF)
set(OCCSIM_FUZZ_COVERAGE "")
if(OCCSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(OCCSIM_SANITIZED=1)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(OCCSIM_FUZZ ON)
    set(OCCSIM_FUZZ_COVERAGE -fsanitize=fuzzer-no-link)
  endif()
endif()
add_library(occsim_warnings INTERFACE)
target_compile_options(occsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${OCCSIM_WARNINGS_AS_ERRORS}>:-Werror>)

# Dependencies: Debian 12 packages only (scripts/install_deps.sh). See docs/architecture.md.
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Debian's BulletConfig.cmake is broken and CMake's FindBullet is single precision: use the
# double-precision pkg-config module, which also defines BT_USE_DOUBLE_PRECISION.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
# app/float_text.h: the shortest digits of channels.csv's and states.csv's numbers (header only).
find_package(dragonbox 1.1 REQUIRED)
# render/: OSMesa only, never libGL as well (with libGL first every gl call goes to glvnd).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
# assimp 5.2.5 reports itself as 5.2.4.
find_package(assimp 5.2 REQUIRED)
find_package(Threads REQUIRED)

# The Python module (python/) puts occsim's libraries into a shared object: they are compiled
# position independent, and without semantic interposition, so hot code inlines as it does in
# the program. Not in the checked build (a sanitized module needs its runtime preloaded).
option(OCCSIM_PYTHON "Build the Python module (pybind11, Debian's /usr/bin/python3)" ON)
if(OCCSIM_PYTHON AND NOT OCCSIM_SANITIZE)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
  set(PYBIND11_FINDPYTHON ON)
  set(Python_EXECUTABLE /usr/bin/python3)
  find_package(pybind11 2.10 CONFIG REQUIRED)
endif()

add_subdirectory(io)
add_subdirectory(body)
add_subdirectory(channels)
add_subdirectory(post)
add_subdirectory(engine)
add_subdirectory(restraints)
add_subdirectory(scenes)
add_subdirectory(render)
add_subdirectory(app)
if(OCCSIM_FUZZ)
  add_subdirectory(fuzz)
endif()
if(OCCSIM_PYTHON AND NOT OCCSIM_SANITIZE)
  add_subdirectory(python)
endif()

include(CTest)
if(BUILD_TESTING)
  find_package(doctest REQUIRED)
  add_subdirectory(tests)
endif()

option(OCCSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
if(OCCSIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
