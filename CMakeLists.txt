cmake_minimum_required(VERSION 3.20)
project(e2edrive VERSION 0.2.0 LANGUAGES C CXX)

# Release by default: the engine is judged by its speed, and tests run against the same build.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Only the C ABI (E2E_API) is exported from libe2edrive.so.
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(E2E_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(E2E_WERROR "Treat warnings as errors" OFF)
option(E2E_BUILD_TESTS "Build the GoogleTest unit tests" ON)
option(E2E_FUZZ "Build libFuzzer targets (needs clang)" OFF)
# Use-after-destroy checks of the C ABI's handles (capi/src/handle_registry.hpp): on where bugs are
# hunted (Debug, the sanitizer build), off in Release, whose calls then pay nothing for them. The
# default is taken when the build folder is first configured; -DE2E_CHECK_HANDLES=ON|OFF overrides.
if(CMAKE_BUILD_TYPE STREQUAL "Debug" OR E2E_SANITIZE)
  set(e2e_check_handles_default ON)
else()
  set(e2e_check_handles_default OFF)
endif()
option(E2E_CHECK_HANDLES "Check C ABI handles for use after destroy (default: Debug and E2E_SANITIZE)"
       ${e2e_check_handles_default})

set(E2E_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
                 -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
if(E2E_WERROR)
  list(APPEND E2E_WARNINGS -Werror)
endif()

if(E2E_SANITIZE)
  # -O1 -g1 (line tables): what the sanitizers' reports need, at about half the compile time of
  # -O2 -g (world.cpp: 3.5 s against 7.1 s),
  # which keeps the sanitized stage of ./e2e test within its budget on two cores.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(pugixml REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(Bullet REQUIRED)
# GLVND: libEGL for the context, libOpenGL for the core-profile GL entry points.
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)

# CARLA's maps live beside the repository (../shared/maps); tests skip what needs them when absent.
set(E2E_SHARED_MAPS_DIR "${CMAKE_SOURCE_DIR}/../shared/maps" CACHE PATH "Folder with CARLA's Town01/Town02 .xodr")

if(E2E_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(core)
add_subdirectory(capi)
add_subdirectory(examples)
if(E2E_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(E2E_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
