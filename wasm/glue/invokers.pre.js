// SPDX-License-Identifier: MIT
// Linked into dist/inbetween.mjs with --pre-js (wasm/CMakeLists.txt); runs inside the
// Emscripten factory, before the module is instantiated.
//
// Embind builds one JS invoker per bound function, method and constructor
// (craftInvokerFunction: source text compiled with `new Function`), all of them while the
// module starts: about 270 of them, a third of load()'s time. Most programs call a handful.
// Each invoker is built on its first call, by a small stand-in that keeps it afterwards.
//
// The stand-in also puts the C stack pointer back when a call throws: a C++ error reaches JS
// as an exception thrown from inside WebAssembly (wasm/bindings/common.hpp), and the frames
// it unwinds never pop their share of the C stack (32-48 bytes per error with
// -fwasm-exceptions in emcc 3.1.6), so the 5 MB stack would overflow after ~160k caught
// errors. Every Embind entry point passes through here, so none can miss it.
//
// craftInvokerFunction is a function declaration of Embind's library (emcc 3.1.6,
// src/embind/embind.js), hoisted in the factory's scope: reassigning it here replaces it for
// every registration. A toolchain without that name fails here, loudly, on the first load.
(function buildInvokersOnFirstCall() {
  // Embind compiles an invoker's source with new_(Function, [...params, body]), and new_
  // compiles a named wrapper function for any constructor first: Function.apply(null, args)
  // is the same function for one compilation instead of two.
  var newNow = new_;
  new_ = function (constructor, argumentList) {
    return constructor === Function ? Function.apply(null, argumentList) : newNow(constructor, argumentList);
  };
  var craftNow = craftInvokerFunction;
  craftInvokerFunction = function (humanName, argTypes, classType, cppInvokerFunc, cppTargetFunc) {
    var invoker;
    return function () {
      if (invoker === undefined) invoker = craftNow(humanName, argTypes, classType, cppInvokerFunc, cppTargetFunc);
      var sp = stackSave();
      try {
        return invoker.apply(this, arguments);
      } catch (e) {
        stackRestore(sp);
        throw e;
      }
    };
  };
})();
