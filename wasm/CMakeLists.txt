# SPDX-License-Identifier: MIT
# The WASM build: core/src/*.cpp + wasm/bindings/*.cpp -> dist/inbetween.wasm and its
# Emscripten glue dist/inbetween.mjs (an ES module exporting the factory createInbetween), and
# the eases alone -> dist/inbetween-easing.wasm + .mjs (the subpath 'inbetween/easing');
# wasm/js/loader.js fetches or reads the .wasm and hands the compiled module to the factory.
# Reached from the top-level CMakeLists.txt under Emscripten's toolchain:
#
#   emcmake cmake -B build-wasm && cmake --build build-wasm -j2     (scripts/build-wasm.sh)
#
# Every flag and every workaround for Debian's emcc 3.1.6 lives in this file, each with its
# reason. Builds are incremental (CMake tracks sources, headers and flags); a sources glob with
# CONFIGURE_DEPENDS picks up new files in core/src/ and wasm/bindings/ on the next build.

# compile_commands.json in build-wasm/ lets clangd read the bindings with emcc's flags.
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Include folders spelled out in it (the toolchain would hide them in a response file).
set(CMAKE_CXX_USE_RESPONSE_FILE_FOR_INCLUDES OFF)

# The flags below are the whole story: no build-type flags (-DNDEBUG etc.) from the toolchain.
set(CMAKE_CXX_FLAGS_RELEASE "")
set(CMAKE_CXX_FLAGS_DEBUG "")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "")
set(CMAKE_CXX_FLAGS_MINSIZEREL "")
set(CMAKE_EXE_LINKER_FLAGS_RELEASE "")

# GLM is header-only and lives in /usr/include. Never -I/usr/include (its glibc headers break
# emcc's own libc): a folder holding only a link to glm/. NO_CMAKE_FIND_ROOT_PATH: the
# toolchain would otherwise look inside emcc's sysroot only.
find_path(INBETWEEN_GLM_PARENT glm/glm.hpp PATHS /usr/include /usr/local/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)
set(glm_only ${CMAKE_CURRENT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${glm_only})
file(CREATE_LINK ${INBETWEEN_GLM_PARENT}/glm ${glm_only}/glm SYMBOLIC)

# Shared by compile and link: the two must agree.
#   -O3          the kernels are the product; link-time -O3 also runs binaryen's optimizer.
#   -msimd128    the kernels use SIMD128 (relaxed SIMD: LLVM 14 emits pre-standard opcodes that Node 20 rejects).
#   -fwasm-exceptions  C++ errors become JS exceptions (InvalidArgument -> RangeError); needed
#                at compile AND link time, or the link falls back to JS-based exceptions.
set(wasm_common_flags -O3 -msimd128 -fwasm-exceptions)

# Two modules from the same objects:
#   dist/inbetween.wasm         every topic (the package: 'inbetween')
#   dist/inbetween-easing.wasm  the eases only (the subpath 'inbetween/easing')
# The core is a static library, compiled once: each module's linker takes the objects its
# bindings reach. The bindings are EMSCRIPTEN_BINDINGS blocks that nothing references (static
# constructors register them), so each module lists its binding objects itself.
file(GLOB core_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/src/*.cpp)
file(GLOB binding_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/wasm/bindings/*.cpp)
set(easing_binding_sources
  ${PROJECT_SOURCE_DIR}/wasm/bindings/easing.cpp
  ${PROJECT_SOURCE_DIR}/wasm/bindings/heap.cpp
  ${PROJECT_SOURCE_DIR}/wasm/bindings/registry.cpp)
set(other_binding_sources ${binding_sources})
list(REMOVE_ITEM other_binding_sources ${easing_binding_sources})

add_library(inbetween_wasm_core STATIC ${core_sources})
add_library(inbetween_wasm_easing_bindings OBJECT ${easing_binding_sources})
add_library(inbetween_wasm_other_bindings OBJECT ${other_binding_sources})
# The threaded module (dist/inbetween-threads.wasm, load({ threads }) with threads > 1): the
# same core and bindings compiled again with -pthread (atomics and bulk memory: wasm-ld links
# a shared memory only from objects that all have them), plus the binding of
# set_thread_count / thread_count (wasm/bindings/threads/).
add_library(inbetween_wasm_core_threads STATIC ${core_sources})
add_library(inbetween_wasm_threads_bindings OBJECT ${binding_sources} ${PROJECT_SOURCE_DIR}/wasm/bindings/threads/threads.cpp)
foreach(lib inbetween_wasm_core inbetween_wasm_easing_bindings inbetween_wasm_other_bindings
    inbetween_wasm_core_threads inbetween_wasm_threads_bindings)
  target_include_directories(${lib} PRIVATE ${PROJECT_SOURCE_DIR}/core/include)
  target_include_directories(${lib} SYSTEM PRIVATE ${glm_only})
  # -DNDEBUG: no assert() (GLM's index checks) and no __assert_fail message strings in the module.
  target_compile_options(${lib} PRIVATE ${wasm_common_flags} -Wall -Wextra -DNDEBUG)
endforeach()
foreach(lib inbetween_wasm_core_threads inbetween_wasm_threads_bindings)
  target_compile_options(${lib} PRIVATE -pthread)
endforeach()
# C++ exceptions under -pthread in emcc 3.1.6 (LLVM 14): the code LLVM emits in a catch block
# that names a type passes the landing pad's index to the personality function through
# __wasm_lpad_context as an ordinary global, but libunwind (Unwind-wasm.c) declares it
# thread_local. With a shared memory the two do not meet: the catch block writes at the
# address 0 and the personality reads zeros, so no typed catch ever matches (every InvalidArgument
# would leave as "unexpected C++ exception") and the first bytes of memory are overwritten.
# Fixed in LLVM 15 (the compiler side made thread_local). Here the toolchain's own Unwind-wasm.c
# is compiled with thread_local defined away (threads.h spells it _Thread_local), so both sides
# use one global; the linker then takes these definitions instead of libunwind's. One global
# for all threads is enough: only the calling thread runs typed catch blocks (the pool's
# threads catch with catch (...), which needs no personality call: core/src/parallel.cpp).
enable_language(C)
set(CMAKE_C_FLAGS_RELEASE "")
set(unwind_dir ${EMSCRIPTEN_ROOT_PATH}/system/lib/libunwind)
add_library(inbetween_wasm_threads_unwind OBJECT ${unwind_dir}/src/Unwind-wasm.c)
target_include_directories(inbetween_wasm_threads_unwind PRIVATE ${unwind_dir}/include ${unwind_dir}/src)
target_compile_options(inbetween_wasm_threads_unwind PRIVATE -O2 -fwasm-exceptions -pthread
  -D__USING_WASM_EXCEPTIONS__ -DNDEBUG -D_LIBUNWIND_DISABLE_VISIBILITY_ANNOTATIONS -D_Thread_local=)
set_source_files_properties(${PROJECT_SOURCE_DIR}/wasm/bindings/threads/threads.cpp PROPERTIES COMPILE_OPTIONS -Oz)
# The bindings only marshal arguments (the kernels are in core/src): -Oz, smaller code, no
# measurable cost per call.
set_source_files_properties(${binding_sources} PROPERTIES COMPILE_OPTIONS -Oz)

# dist/ holds what the package ships.
set(dist ${PROJECT_SOURCE_DIR}/dist)

# inbetween_wasm_module(TARGET NAME FACTORY CORE lib OBJECTS libs... [PRE_JS files...]
#   [LINK_OPTIONS flags...] [EXTRA_OUTPUTS suffixes...]): links dist/NAME.wasm and its glue
# dist/NAME.mjs, an ES module whose default export is the factory FACTORY(), from the object
# libraries OBJECTS and the static library CORE; EXTRA_OUTPUTS are more files emcc writes
# beside them (NAME + suffix), copied to dist/ too.
function(inbetween_wasm_module target name factory)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "CORE" "OBJECTS;PRE_JS;LINK_OPTIONS;EXTRA_OUTPUTS")
  set(objects)
  foreach(lib ${arg_OBJECTS})
    list(APPEND objects $<TARGET_OBJECTS:${lib}>)
  endforeach()
  add_executable(${target} ${objects})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${name} SUFFIX .mjs LINKER_LANGUAGE CXX)
  target_link_libraries(${target} PRIVATE ${arg_CORE})
  # Embind's JS invokers built on first call, each resetting the C stack after a failed call
  # (a JS exception unwinding WASM frames does not pop them): wasm/glue/invokers.pre.js.
  set(pre_js ${CMAKE_CURRENT_SOURCE_DIR}/glue/invokers.pre.js ${arg_PRE_JS})
  set(pre_js_options)
  foreach(file ${pre_js})
    list(APPEND pre_js_options "SHELL:--pre-js ${file}")  # SHELL: CMake would merge repeated --pre-js
  endforeach()
  target_link_options(${target} PRIVATE ${wasm_common_flags}
    # Embind: the bindings are EMSCRIPTEN_BINDINGS blocks.
    --bind
    # Batch calls and meshes grow the heap as needed.
    -sALLOW_MEMORY_GROWTH=1
    # A factory function exported as an ES module (wasm/js/index.js imports it).
    -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=${factory}
    # Function names for scripts/sizes.mjs --breakdown (a file beside the output, not shipped).
    --emit-symbol-map
    # The core does no I/O.
    -sFILESYSTEM=0
    ${pre_js_options}
    -sEXPORTED_RUNTIME_METHODS=stackSave,stackRestore
    ${arg_LINK_OPTIONS})
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${pre_js})
  # Debian's emcc runs its JS optimizer (at link time) with the machine's Node, which finds
  # Debian's acorn only through NODE_PATH.
  set_target_properties(${target} PROPERTIES
    CXX_LINKER_LAUNCHER "${CMAKE_COMMAND};-E;env;NODE_PATH=/usr/share/nodejs")
  # Copied into dist/ by rename, so a reader (a test running meanwhile) never sees half a file.
  set(built $<TARGET_FILE_DIR:${target}>)
  set(outputs)
  set(copies)
  foreach(suffix .wasm .mjs ${arg_EXTRA_OUTPUTS})
    list(APPEND outputs ${dist}/${name}${suffix})
    list(APPEND copies
      COMMAND ${CMAKE_COMMAND} -E copy ${built}/${name}${suffix} ${dist}/${name}${suffix}.tmp
      COMMAND ${CMAKE_COMMAND} -E rename ${dist}/${name}${suffix}.tmp ${dist}/${name}${suffix})
  endforeach()
  add_custom_command(OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${dist}
    ${copies}
    DEPENDS ${target}
    COMMENT "dist/${name}.mjs + dist/${name}.wasm")
  add_custom_target(${target}_dist ALL DEPENDS ${outputs})
endfunction()

# ENVIRONMENT=web: one glue file for Node and browsers. emcc 3.1.6's node environment emits
# __dirname/require code that breaks an ES module in Node, and its web loader cannot read a
# file path: wasm/js/loader.js compiles the .wasm itself and passes instantiateWasm.
inbetween_wasm_module(inbetween_wasm inbetween createInbetween
  CORE inbetween_wasm_core OBJECTS inbetween_wasm_easing_bindings inbetween_wasm_other_bindings
  LINK_OPTIONS -sENVIRONMENT=web)
inbetween_wasm_module(inbetween_easing_wasm inbetween-easing createInbetweenEasing
  CORE inbetween_wasm_core OBJECTS inbetween_wasm_easing_bindings
  LINK_OPTIONS -sENVIRONMENT=web)
# The threaded module: every topic, its kernels split over pthreads sharing one memory.
#   -pthread           a shared WebAssembly.Memory and Web Workers for the pthreads; emcc also
#                      writes inbetween-threads.worker.js, the script each pthread's Worker runs.
#   ENVIRONMENT=web,worker  the glue runs on a page, in a Worker (each pthread), and in Node:
#                      there wasm/js/threads.js hands it a Worker class built on worker_threads
#                      (emcc's own node environment needs require and __dirname, which an ES
#                      module does not have; wasm/glue/threads.pre.js).
#   PTHREAD_POOL_SIZE=0  no Worker started before the module is ready: load() does not wait for
#                      threads; set_thread_count starts them, and a kernel uses the ones already
#                      running (core/src/parallel.cpp).
#   MAXIMUM_MEMORY     a shared memory is declared with its maximum up front (the browser
#                      reserves that address space); 2 GiB, the single-thread module's limit too,
#                      so the same inputs fit in both.
inbetween_wasm_module(inbetween_threads_wasm inbetween-threads createInbetweenThreads
  CORE inbetween_wasm_core_threads OBJECTS inbetween_wasm_threads_bindings inbetween_wasm_threads_unwind
  PRE_JS ${CMAKE_CURRENT_SOURCE_DIR}/glue/threads.pre.js
  LINK_OPTIONS -pthread -sENVIRONMENT=web,worker -sPTHREAD_POOL_SIZE=0 -sMAXIMUM_MEMORY=2147483648
  EXTRA_OUTPUTS .worker.js)
