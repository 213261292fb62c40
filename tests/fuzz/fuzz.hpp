// tests/fuzz/fuzz.hpp: what every libFuzzer target shares.
//
// - Input: decodes the fuzzer's bytes into numbers, counts and flags. One byte is one
//   ordinary value (a number on a 1/8 grid, a count, a flag), so short inputs build real
//   curves and meshes and mutations move values by small steps; reserved tag bytes give the
//   hostile values (NaN, infinities, 1e308, denormals, raw bit patterns). Reading past the
//   end gives zeros, so every input decodes.
// - The verdict: inbetween::InvalidArgument is a valid answer (the input was refused);
//   any other exception is a finding (printed, then abort()), and so is a failed
//   FUZZ_CHECK on what a call that returned normally gave back.
// - INBETWEEN_FUZZ_TRACE=1 (environment) prints every decoded value: replay a finding's
//   input with it to read what the target built.
// - INBETWEEN_FUZZ_NUMBERS=moderate (environment) keeps numbers finite with magnitudes 0 or in
//   [1e-12, 1e6]: for runs that should look past the overflow class.
#pragma once

#include <glm/glm.hpp>  // vectors with their common, geometric and relational functions

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "inbetween/errors.hpp"

namespace fuzz {

// INBETWEEN_FUZZ_NUMBERS=moderate in the environment.
bool moderateNumbers();

[[noreturn]] inline void finding(const char* what, const char* file, int line) {
    std::fprintf(stderr, "\nFUZZ FINDING at %s:%d: %s\n", file, line, what);
    std::fflush(stderr);
    std::abort();
}

// A property of a normal return; on failure the fuzzer records the input as a crash.
#define FUZZ_CHECK(cond)                                                  \
    do {                                                                  \
        if (!(cond)) ::fuzz::finding("check failed: " #cond, __FILE__, __LINE__); \
    } while (0)

class Input {
public:
    Input(const std::uint8_t* data, std::size_t size) : p_(data), end_(data + size) {}

    std::size_t remaining() const { return static_cast<std::size_t>(end_ - p_); }
    bool empty() const { return p_ == end_; }

    std::uint8_t byte() { return p_ < end_ ? *p_++ : 0; }
    bool flag();
    // An index into a choice of n (n >= 1).
    std::size_t choice(std::size_t n);

    // A count in [lo, hi] (two bytes when the range is wider than a byte).
    int count(int lo, int hi);
    // An integer argument whose documented range is [lo, hi]: mostly in [lo, cheapHi] (the
    // affordable part of the range), sometimes just outside it (lo - 1, hi + 1) or an
    // extreme (INT_MIN, INT_MAX, -1, 0), so both the work and the validation are exercised
    // without spending the run on legitimately slow inputs at the top of the range.
    int wild(int lo, int hi, int cheapHi);

    // Any double: one byte is a number on a 1/8 grid in [-12, 11.875]; tags give the rest.
    double number();
    // Mostly in [0, 1] (one byte, 1/191 steps); the same tags otherwise.
    double unit();
    // Mostly > 0: (byte + 1) / 32 in (0, 6]; tags otherwise.
    double positive();

    glm::dvec2 vec2();
    glm::dvec3 vec3();
    std::vector<double> numbers(std::size_t n);
    std::vector<glm::dvec2> points2(std::size_t n);
    std::vector<glm::dvec3> points3(std::size_t n);
    // Increasing values from non-negative steps (a step of 0 or a tag breaks the rule now
    // and then, as it should).
    std::vector<double> increasing(std::size_t n, double start = 0.0);
    std::string text(std::size_t maxLength);

private:
    int countRaw(int lo, int hi);
    int wildRaw(int lo, int hi, int cheapHi);
    double raw();
    double decode(std::uint8_t b, bool unitRange);

    const std::uint8_t* p_;
    const std::uint8_t* end_;
};

inline bool finite(double v) { return std::isfinite(v); }
inline bool finite(const glm::dvec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }
inline bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
template <class T>
bool allFinite(const std::vector<T>& v) {
    for (const T& x : v)
        if (!finite(x)) return false;
    return true;
}
inline bool allFinite(const double* v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

// Runs one input: InvalidArgument is a refusal (fine); any other exception is a finding.
template <class F>
int run(F&& body) {
    try {
        body();
    } catch (const inbetween::InvalidArgument&) {
        // the library said no, with its own exception type: a valid answer
    } catch (const std::exception& e) {
        std::fprintf(stderr, "\nFUZZ FINDING: an exception other than InvalidArgument: %s\n",
                     e.what());
        std::fflush(stderr);
        std::abort();
    } catch (...) {
        finding("an exception of a non-std type", __FILE__, __LINE__);
    }
    return 0;
}

// The same verdict for one call inside a target that goes on after a refusal.
template <class F>
bool tries(F&& call) {
    try {
        call();
        return true;
    } catch (const inbetween::InvalidArgument&) {
        return false;
    }
}

}  // namespace fuzz
