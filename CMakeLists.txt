cmake_minimum_required(VERSION 3.25)
project(b747sim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(B747SIM_BUILD_TESTS "Build unit tests and benchmarks" ON)
option(B747SIM_WERROR "Treat warnings as errors" OFF)
option(B747SIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# Dependencies: Debian 12 packages only (tools/install-deps.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)
endif()

# Warnings and sanitizers apply to our targets only, through this interface target.
add_library(b747_options INTERFACE)
target_compile_options(b747_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion
                       -Wno-missing-field-initializers)  # C++20 designated initializers
if(B747SIM_WERROR)
  target_compile_options(b747_options INTERFACE -Werror)
endif()
if(B747SIM_SANITIZE)
  target_compile_options(b747_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(b747_options INTERFACE -fsanitize=address,undefined)
endif()

# One library per top-level folder; sources are globbed so each folder owns its file list.
function(b747_library name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  list(FILTER srcs EXCLUDE REGEX "/main\\.cpp$")
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE b747_options)
endfunction()

add_subdirectory(aircraft)
add_subdirectory(control)
add_subdirectory(fdi)
add_subdirectory(app)

if(B747SIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
