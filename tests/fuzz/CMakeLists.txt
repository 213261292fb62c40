# tests/fuzz: libFuzzer targets for the core, under AddressSanitizer + UndefinedBehaviorSanitizer.
# A project of its own (configure with Debian's clang):
#   cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-19
# Each fuzz_NAME.cpp here becomes the executable fuzz_NAME; scripts/test.sh's fuzz stage
# builds them and runs each for a bounded time (see README.md beside this file).
cmake_minimum_required(VERSION 3.16)
project(inbetween_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: -DCMAKE_CXX_COMPILER=clang++-19")
endif()

get_filename_component(INBETWEEN_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)

# -O1 with line tables: fast enough under the sanitizers, stacks with file:line, quicker to
# build than full debug info. Every report is fatal.
set(FUZZ_SANITIZERS address,undefined)
set(FUZZ_FLAGS -O1 -gline-tables-only -fno-omit-frame-pointer -fsanitize=${FUZZ_SANITIZERS}
  -fno-sanitize-recover=all)

# The core once, instrumented for coverage (fuzzer-no-link) and the sanitizers.
file(GLOB FUZZ_CORE_SOURCES CONFIGURE_DEPENDS ${INBETWEEN_ROOT}/core/src/*.cpp)
add_library(inbetween_core_fuzz STATIC ${FUZZ_CORE_SOURCES})
target_include_directories(inbetween_core_fuzz PUBLIC ${INBETWEEN_ROOT}/core/include)
target_include_directories(inbetween_core_fuzz SYSTEM PUBLIC ${GLM_INCLUDE_DIR})
target_compile_options(inbetween_core_fuzz PUBLIC ${FUZZ_FLAGS} -fsanitize=fuzzer-no-link)

# What the targets share: the input decoding and the curve and mesh builders.
add_library(inbetween_fuzz_support STATIC input.cpp curve_input.cpp mesh_input.cpp)
target_link_libraries(inbetween_fuzz_support PUBLIC inbetween_core_fuzz)

file(GLOB FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${FUZZ_TARGETS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE inbetween_fuzz_support)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${FUZZ_SANITIZERS})
endforeach()
