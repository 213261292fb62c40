# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.16)
project(inbetween VERSION 0.1.0 LANGUAGES CXX)

# The core is portable C++17: no Emscripten, no I/O, no globals. The same sources build
# natively (this file) and to WASM (wasm/CMakeLists.txt, under `emcmake cmake -B build-wasm`).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Under Emscripten's toolchain this tree builds the WASM module only.
if(EMSCRIPTEN)
  add_subdirectory(wasm)
  return()
endif()

option(INBETWEEN_BUILD_TESTS "Build the Catch2 suite" ON)
option(INBETWEEN_BUILD_BENCH "Build the native benchmark" ON)
option(INBETWEEN_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)

if(INBETWEEN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

file(GLOB INBETWEEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/src/*.cpp)
add_library(inbetween_core ${INBETWEEN_SOURCES})
add_library(inbetween::core ALIAS inbetween_core)
set_target_properties(inbetween_core PROPERTIES EXPORT_NAME core OUTPUT_NAME inbetween)
target_compile_features(inbetween_core PUBLIC cxx_std_17)
target_include_directories(inbetween_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(inbetween_core SYSTEM PUBLIC $<BUILD_INTERFACE:${GLM_INCLUDE_DIR}>)
target_compile_options(inbetween_core PRIVATE -Wall -Wextra -Wpedantic)
# The pool behind set_thread_count (core/src/parallel.cpp) runs std::threads.
find_package(Threads REQUIRED)
target_link_libraries(inbetween_core PUBLIC Threads::Threads)

# ---- header check: each public header compiles on its own (-Wall -Wextra -Wpedantic
# -Werror, C++17) and declares inbetween::InvalidArgument, which its functions throw ----
option(INBETWEEN_CHECK_HEADERS "Compile every public header alone (part of the default build)" ON)
if(INBETWEEN_CHECK_HEADERS)
  file(GLOB INBETWEEN_PUBLIC_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/include/inbetween/*.hpp)
  set(INBETWEEN_HEADER_UNITS)
  foreach(header ${INBETWEEN_PUBLIC_HEADERS})
    get_filename_component(name ${header} NAME)
    set(unit ${CMAKE_CURRENT_BINARY_DIR}/header_check/${name}.cpp)
    file(GENERATE OUTPUT ${unit} CONTENT
      "#include <inbetween/${name}>\nstatic_assert(sizeof(inbetween::InvalidArgument) > 0, \"${name} declares InvalidArgument\");\n")
    list(APPEND INBETWEEN_HEADER_UNITS ${unit})
  endforeach()
  add_library(inbetween_header_check OBJECT ${INBETWEEN_HEADER_UNITS})
  target_include_directories(inbetween_header_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core/include)
  target_include_directories(inbetween_header_check SYSTEM PRIVATE ${GLM_INCLUDE_DIR})
  target_compile_options(inbetween_header_check PRIVATE -Wall -Wextra -Wpedantic -Werror)
endif()

# ---- install + find_package(inbetween) ----
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS inbetween_core EXPORT inbetweenTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY core/include/inbetween DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT inbetweenTargets NAMESPACE inbetween:: FILE inbetweenTargets.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/inbetween)
configure_package_config_file(cmake/inbetweenConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/inbetweenConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/inbetween)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/inbetweenConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/inbetweenConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/inbetweenConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/inbetween)

# ---- tests ----
if(INBETWEEN_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  file(GLOB INBETWEEN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/native/*.cpp)
  add_executable(inbetween_tests ${INBETWEEN_TEST_SOURCES})
  target_link_libraries(inbetween_tests PRIVATE inbetween::core Catch2::Catch2)
  include(Catch)
  catch_discover_tests(inbetween_tests)
endif()

# Each bench/native/topics/NAME.cpp is its own inbetween_bench_NAME (scripts/bench.sh runs
# them all), so topics never edit a shared file.
if(INBETWEEN_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/native/topics)
  add_custom_target(inbetween_benches)
  file(GLOB INBETWEEN_TOPIC_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/native/topics/*.cpp)
  foreach(src ${INBETWEEN_TOPIC_BENCHES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(inbetween_bench_${name} ${src})
    target_include_directories(inbetween_bench_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bench/native)
    target_link_libraries(inbetween_bench_${name} PRIVATE inbetween::core)
    add_dependencies(inbetween_benches inbetween_bench_${name})
  endforeach()
endif()
