# SPDX-License-Identifier: MIT
# A downstream project: checks that `cmake --install` gives a working find_package(inbetween).
# scripts/test.sh configures it with -DCMAKE_PREFIX_PATH=<install prefix>.
cmake_minimum_required(VERSION 3.16)
project(inbetween_consumer LANGUAGES CXX)

find_package(inbetween 0.1 REQUIRED)
message(STATUS "inbetween ${inbetween_VERSION} found in ${inbetween_DIR}")

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE inbetween::core)
