// tests/fuzz/input.cpp: fuzz::Input, the decoding of fuzzer bytes (see fuzz.hpp). Compiled
// once for every target (out of line: inlined into each call site it made the targets slow
// to compile).
#include "fuzz.hpp"

namespace fuzz {

bool moderateNumbers() {
    static const bool moderate = [] {
        const char* v = std::getenv("INBETWEEN_FUZZ_NUMBERS");
        return v != nullptr && std::strcmp(v, "moderate") == 0;
    }();
    return moderate;
}

namespace {
// INBETWEEN_FUZZ_TRACE=1: every decoded value to stderr, for reading a finding's input.
bool tracing() {
    static const bool on = std::getenv("INBETWEEN_FUZZ_TRACE") != nullptr;
    return on;
}
template <class T>
T traced(const char* kind, T v) {
    if (tracing()) std::fprintf(stderr, "  %s %.17g\n", kind, static_cast<double>(v));
    return v;
}
}  // namespace

int Input::count(int lo, int hi) { return traced("count", countRaw(lo, hi)); }
int Input::wild(int lo, int hi, int cheapHi) { return traced("wild", wildRaw(lo, hi, cheapHi)); }

int Input::countRaw(int lo, int hi) {
    const unsigned span = static_cast<unsigned>(hi - lo) + 1u;
    unsigned v = byte();
    if (span > 256u) v = (v << 8) | byte();
    return lo + static_cast<int>(v % span);
}

int Input::wildRaw(int lo, int hi, int cheapHi) {
    const std::uint8_t tag = byte();
    switch (tag) {
        case 0xF8: return lo - 1;
        case 0xF9: return hi + 1;
        case 0xFA: return std::numeric_limits<int>::min();
        case 0xFB: return std::numeric_limits<int>::max();
        case 0xFC: return -1;
        case 0xFD: return 0;
        default: break;
    }
    const unsigned span = static_cast<unsigned>(cheapHi - lo) + 1u;
    unsigned v = tag;
    if (span > 248u) v = (v << 8) | byte();
    return lo + static_cast<int>(v % span);
}

bool Input::flag() { return traced("flag", (byte() & 1) != 0); }
std::size_t Input::choice(std::size_t n) { return traced("choice", byte() % n); }

double Input::number() { return traced("number", decode(byte(), false)); }
double Input::unit() { return traced("unit", decode(byte(), true)); }
double Input::positive() {
    const std::uint8_t b = byte();
    return traced("positive", b < 0xC0 ? (b + 1) / 32.0 : decode(b, false));
}

glm::dvec2 Input::vec2() {
    const double x = number();
    return {x, number()};
}
glm::dvec3 Input::vec3() {
    const double x = number(), y = number();
    return {x, y, number()};
}

std::vector<double> Input::numbers(std::size_t n) {
    std::vector<double> v(n);
    for (double& x : v) x = number();
    return v;
}
std::vector<glm::dvec2> Input::points2(std::size_t n) {
    std::vector<glm::dvec2> v(n);
    for (auto& x : v) x = vec2();
    return v;
}
std::vector<glm::dvec3> Input::points3(std::size_t n) {
    std::vector<glm::dvec3> v(n);
    for (auto& x : v) x = vec3();
    return v;
}

std::vector<double> Input::increasing(std::size_t n, double start) {
    std::vector<double> v(n);
    double t = start;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t b = byte();
        t += b < 0xC0 ? b / 64.0 : decode(b, false);
        v[i] = traced("increasing", t);
    }
    return v;
}

std::string Input::text(std::size_t maxLength) {
    const std::size_t n = choice(maxLength + 1);
    std::string s;
    for (std::size_t i = 0; i < n; ++i) s += static_cast<char>(byte());
    return s;
}

double Input::raw() {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = (bits << 8) | byte();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
}

double Input::decode(std::uint8_t b, bool unitRange) {
    const double grid = unitRange ? b / 191.0 : (static_cast<int>(b % 192) - 96) / 8.0;
    if (b < 0xC0) return grid;
    double v;
    switch (b) {
        case 0xC0: v = raw(); break;
        case 0xC1: {  // a finer grid: int16 / 1024
            const int hi = byte();
            v = static_cast<std::int16_t>((hi << 8) | byte()) / 1024.0;
            break;
        }
        case 0xC2: {  // a grid value times 10^e, e in [-24, 24]
            const double m = (static_cast<int>(byte()) - 128) / 8.0;
            v = m * std::pow(10.0, static_cast<int>(byte() % 49) - 24);
            break;
        }
        case 0xC3: v = 0.0; break;
        case 0xC4: v = -0.0; break;
        case 0xC5: v = std::numeric_limits<double>::quiet_NaN(); break;
        case 0xC6: v = std::numeric_limits<double>::infinity(); break;
        case 0xC7: v = -std::numeric_limits<double>::infinity(); break;
        case 0xC8: v = 1e308; break;
        case 0xC9: v = -1e308; break;
        case 0xCA: v = std::numeric_limits<double>::max(); break;
        case 0xCB: v = std::numeric_limits<double>::denorm_min(); break;
        case 0xCC: v = -std::numeric_limits<double>::denorm_min(); break;
        case 0xCD: v = std::numeric_limits<double>::min(); break;
        case 0xCE: v = 1e-300; break;
        case 0xCF: v = 1e300; break;
        case 0xD0: v = 1e-12; break;
        case 0xD1: v = 1e-9; break;
        case 0xD2: v = std::nextafter(1.0, 0.0); break;
        case 0xD3: v = std::nextafter(1.0, 2.0); break;
        case 0xD4: v = 1e-6; break;
        case 0xD5: v = 3.141592653589793; break;
        case 0xD6: v = 1e6; break;
        case 0xD7: v = -1e6; break;
        case 0xD8: v = 1.0; break;
        case 0xD9: v = -1.0; break;
        case 0xDA: v = 0.5; break;
        case 0xDB: v = 1e-15; break;
        case 0xDC: v = 1e15; break;
        default: v = grid; break;
    }
    if (moderateNumbers() &&
        !(std::isfinite(v) && std::fabs(v) <= 1e6 && (v == 0.0 || std::fabs(v) >= 1e-12)))
        v = grid;
    return v;
}

}  // namespace fuzz
