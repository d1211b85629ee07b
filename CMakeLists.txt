cmake_minimum_required(VERSION 3.21)
project(quatview VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)  # build/compile_commands.json, for scripts/check-tidy and editors
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(QUATVIEW_WERROR "Treat compiler warnings as errors" OFF)
option(QUATVIEW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(QUATVIEW_TESTS "Build the test suite" ON)
option(QUATVIEW_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; see tests/fuzz/README.md)" OFF)

# Warnings for our own targets only (third-party headers come in as SYSTEM includes).
add_library(quatview_warnings INTERFACE)
target_compile_options(quatview_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${QUATVIEW_WERROR}>:-Werror>)

if(QUATVIEW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(PNG REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_program(GLAD_EXECUTABLE glad REQUIRED)

# The layers of src/, in the order they build on each other (cmake/layers.cmake checks the includes).
include(cmake/layers.cmake)
foreach(layer core image scene gltf ibl render host verify viewer cli commands suite window app)
  add_subdirectory(src/${layer})
endforeach()
quatview_check_layers()
add_subdirectory(packaging)
add_subdirectory(bench)

if(QUATVIEW_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(QUATVIEW_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
