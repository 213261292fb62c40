// SPDX-License-Identifier: MIT
// Exporting speed control to CSS / SVG: linear(), cubic-bezier(), path(). See css.hpp.
//
// toCssLinear, step by step:
// 1. Pieces. The ease is continuous between its discontinuities() (and the ends, where a jump
//    is detected by comparing s(0) with s(0+) and s(1-) with s(1)). Each jump becomes a
//    double stop (two stops at the same input, the CSS linear() way to jump), placed where
//    the ease really changes within a few ulps of the reported place; the limits are
//    evaluated 1e-11 inside the pieces.
// 2. Greedy stops per piece: from the current stop t_a, the farthest t_b (to within 4 % of the
//    step) whose chord stays within 0.99 tolerance of s(t) at 16 samples in between, the worst
//    refined by golden-section search. The step is predicted from the last one (the chord
//    error of a smooth ease grows as the step squared) inside a bracket that falls back to
//    bisection, so a stop costs a few chord checks. Every stop lies on the graph.
// 3. Rounding: the digits are predicted from a bound (each printed number moves by half a
//    unit of its last digit, which must fit in the margin the chords left); the printed stops
//    are parsed back and their error measured: 64 samples per interval refined around the
//    worst, a 4097-point grid, the midpoints between stops, the stops themselves and the
//    points between each stop and its rounded input (where a rounded jump would show). Points
//    within 1e-12 of a jump are skipped: the value at the jump itself is a convention. It
//    starts one digit below the prediction; a failing attempt stops at its first bad interval
//    and the next has one more digit (up to 17); if 17 digits do not suffice, the failing
//    intervals get a stop at their worst point and it starts again. maxError is the error
//    measured for the stops that are returned. The cost is linear in the stop count.
#include "inbetween/css.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <string>

#include "check.hpp"

namespace inbetween {

using detail::fail;

namespace {

// v with up to `digits` significant digits, fixed notation, trailing zeros trimmed.
std::string formatNumber(double v, int digits) {
    if (v == 0.0 || !std::isfinite(v)) return v == 0.0 ? "0" : (std::isnan(v) ? "NaN" : (v > 0 ? "Infinity" : "-Infinity"));
    char buf[512];
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);
    const int e = std::atoi(std::strchr(buf, 'e') + 1);  // exponent after rounding
    if (e < -30 || e > 30) {
        // Scientific: trim the mantissa's zeros ("1.5e-40"); valid CSS and SVG numbers.
        std::string s(buf);
        const auto epos = s.find('e');
        std::string mant = s.substr(0, epos);
        if (mant.find('.') != std::string::npos) {
            while (mant.back() == '0') mant.pop_back();
            if (mant.back() == '.') mant.pop_back();
        }
        return mant + "e" + std::to_string(e);
    }
    std::string s;
    if (e < digits) {
        // Fixed notation from the same rounded digits ("%.*f" at digits - 1 - e decimals
        // rounds at the same place): one conversion instead of two.
        const bool negative = buf[0] == '-';
        std::string mant;  // the significant digits, without the point
        for (const char* c = buf + (negative ? 1 : 0); *c != 'e'; ++c)
            if (*c != '.') mant += *c;
        if (negative) s += '-';
        if (e < 0) s += "0." + std::string(static_cast<std::size_t>(-e - 1), '0') + mant;
        else s += mant.substr(0, static_cast<std::size_t>(e) + 1) + "." + mant.substr(static_cast<std::size_t>(e) + 1);
    } else {
        std::snprintf(buf, sizeof buf, "%.0f", v);  // every integer digit
        s = buf;
    }
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

// The shortest formatNumber that parses back to v exactly.
std::string exactNumber(double v) {
    for (int d = 1; d < 17; ++d) {
        const std::string s = formatNumber(v, d);
        if (std::strtod(s.c_str(), nullptr) == v) return s;
    }
    return formatNumber(v, 17);
}

struct Stop {
    double t, s;
    double err = 0.0;  // the chord error from the stop before (unrounded); 0 at jumps
};

struct Worst {
    double err = 0.0;
    double t = 0.0;
};

// Max over (a, b) of |f(t) - chord(t)| from the chord (a, fa) - (b, fb): `samples` interior
// samples, the worst refined by golden-section search between its neighbours.
Worst chordError(const std::function<double(double)>& f, double a, double fa, double b, double fb,
                 int samples = 64) {
    Worst w;
    if (!(b > a)) return w;
    auto err = [&](double t) { return std::fabs(f(t) - (fa + (fb - fa) * (t - a) / (b - a))); };
    int best = -1;
    for (int k = 1; k < samples; ++k) {
        const double t = a + (b - a) * k / samples;
        const double e = err(t);
        if (e > w.err || best < 0) {
            w = {e, t};
            best = k;
        }
    }
    if (best < 0) return w;
    double lo = a + (b - a) * (best - 1) / samples, hi = a + (b - a) * (best + 1) / samples;
    const double g = 0.3819660112501051;
    double x1 = lo + g * (hi - lo), x2 = hi - g * (hi - lo);
    double e1 = err(x1), e2 = err(x2);
    // Down to 1e-7 of the interval: the error is flat at its maximum (quadratic), so that
    // leaves it off by ~1e-14 of itself.
    const double stopWidth = std::max(1e-7 * (b - a), 1e-300);
    for (int it = 0; it < 40 && hi - lo > stopWidth; ++it) {
        if (e1 > e2) {
            hi = x2;
            x2 = x1;
            e2 = e1;
            x1 = lo + g * (hi - lo);
            e1 = err(x1);
        } else {
            lo = x1;
            x1 = x2;
            e1 = e2;
            x2 = hi - g * (hi - lo);
            e2 = err(x2);
        }
    }
    if (e1 > w.err) w = {e1, x1};
    if (e2 > w.err) w = {e2, x2};
    return w;
}


// A linear() output: `digits` significant digits, and 0 below 10^-(digits + 2) (the values
// are fractions of order 1; the measure checks that this, too, keeps the bound).
std::string cssNumber(double v, int digits) {
    return std::fabs(v) < 0.5 * std::pow(10.0, -(digits + 2)) ? "0" : formatNumber(v, digits);
}

// A linear() input, in percent: `digits` significant digits, never flushed to 0 (a stop at
// 1e-9 % is not a stop at 0 %).
std::string cssPercent(double t, int digits) { return formatNumber(100.0 * t, digits); }

// The percentage text whose value, read back as CSS reads it (parse, divide by 100), is t
// itself, shortest first; where no decimal text gives t exactly (1/3: none does), the closest
// found, within a few ulps. For the inputs of jumps: a jump printed off its place leaves a
// window where linear() is a whole step away from the ease.
std::string exactPercent(double t) {
    std::string best = formatNumber(100.0 * t, 17);
    double bestGap = std::fabs(std::strtod(best.c_str(), nullptr) / 100.0 - t);
    // 100 t is rounded once before printing: its neighbours can read back closer.
    std::vector<double> around{100.0 * t};
    for (double down = 100.0 * t, up = 100.0 * t, k = 0; k < 4; ++k) {
        down = std::nextafter(down, -1.0);
        up = std::nextafter(up, 200.0);
        around.push_back(down);
        around.push_back(up);
    }
    for (int d = 1; d <= 17 && bestGap > 0.0; ++d)
        for (double p : around) {
            const std::string s = formatNumber(p, d);
            const double gap = std::fabs(std::strtod(s.c_str(), nullptr) / 100.0 - t);
            if (gap < bestGap || (gap == bestGap && s.size() < best.size())) {
                best = s;
                bestGap = gap;
            }
        }
    return best;
}

// A parsed linear() function, evaluated as CSS Easing Level 2 specifies: the points' inputs
// completed (first 0, last 1, each at least the largest before it, missing ones spread evenly
// between their neighbours), then the output at x from the last point whose input is <= x
// and the next one (equal inputs: the next one's output).
class CssLinearFunction {
public:
    explicit CssLinearFunction(const std::string& css) {
        const std::size_t open = css.find('('), close = css.rfind(')');
        std::string body = css.substr(open + 1, close - open - 1);
        std::vector<std::pair<double, std::vector<double>>> entries;  // output, inputs (0..2)
        std::size_t pos = 0;
        while (pos <= body.size()) {
            const std::size_t comma = std::min(body.find(',', pos), body.size());
            std::pair<double, std::vector<double>> e;
            bool first = true;
            // The item's words, split on spaces (what this file prints between them).
            for (std::size_t w = pos; w < comma;) {
                if (body[w] == ' ') {
                    ++w;
                    continue;
                }
                const std::size_t end = std::min(body.find(' ', w), comma);
                const std::string word = body.substr(w, end - w);
                if (first) e.first = std::strtod(word.c_str(), nullptr);
                else e.second.push_back(std::strtod(word.c_str(), nullptr) / 100.0);  // "x%"
                first = false;
                w = end;
            }
            entries.push_back(e);
            pos = comma + 1;
        }
        std::vector<double> in;
        std::vector<bool> given;
        for (const auto& [out, ins] : entries) {
            if (ins.empty()) {
                out_.push_back(out);
                in.push_back(0.0);
                given.push_back(false);
            }
            for (double x : ins) {
                out_.push_back(out);
                in.push_back(x);
                given.push_back(true);
            }
        }
        const std::size_t n = in.size();
        if (!given[0]) in[0] = 0.0, given[0] = true;
        if (!given[n - 1]) in[n - 1] = 1.0, given[n - 1] = true;
        double largest = in[0];
        for (std::size_t i = 0; i < n; ++i)
            if (given[i]) largest = in[i] = std::max(in[i], largest);
        for (std::size_t i = 1; i < n; ++i) {
            if (given[i]) continue;
            std::size_t j = i;
            while (!given[j]) ++j;
            for (std::size_t k = i; k < j; ++k)
                in[k] = in[i - 1] + (in[j] - in[i - 1]) * static_cast<double>(k - i + 1) / static_cast<double>(j - i + 1);
            i = j;
        }
        in_ = in;
    }
    double operator()(double x) const {
        const auto it = std::upper_bound(in_.begin(), in_.end(), x);
        std::size_t a = it == in_.begin() ? 0 : static_cast<std::size_t>(it - in_.begin()) - 1;
        if (a + 1 >= in_.size()) a = in_.size() - 2;
        const std::size_t b = a + 1;
        if (in_[a] == in_[b]) return out_[b];
        return out_[a] + (out_[b] - out_[a]) * ((x - in_[a]) / (in_[b] - in_[a]));
    }
    const std::vector<double>& inputs() const { return in_; }
    const std::vector<double>& outputs() const { return out_; }

private:
    std::vector<double> in_, out_;
};

// toCssLinear's work, one method a step of the file comment: the ease, the tolerance, and
// the stops found so far.
class LinearExport {
public:
    struct Bad {
        std::size_t interval;
        Worst w;
    };
    struct Attempt {
        CssLinear result;
        std::vector<Bad> bad;
    };

    LinearExport(const DistanceTime& ease, double tolerance) : ease_(ease), tolerance_(tolerance) {}

    // s(t) with t clamped into [0, 1] (limits are evaluated just inside the pieces).
    double at(double t) const { return ease_.at(std::min(std::max(t, 0.0), 1.0)); }

    [[noreturn]] void tooMany(std::size_t stops) const {
        fail(kFn, ": the export needs more than ", kCssMaxStops, " stops at tolerance ", exactNumber(tolerance_),
             " (got ", stops, " so far); raise options.tolerance");
    }

    // 1. Breakpoints: 0, the discontinuities inside (0, 1), 1.
    void findPieces() {
        breaks_ = {0.0};
        std::vector<double> d = ease_.discontinuities();
        if (2 * d.size() + 2 > kCssMaxStops) tooMany(2 * d.size() + 2);
        std::sort(d.begin(), d.end());
        for (double x : d)
            if (std::isfinite(x) && x > breaks_.back() && x < 1.0) breaks_.push_back(x);
        breaks_.push_back(1.0);
        for (std::size_t i = 1; i + 1 < breaks_.size(); ++i) breaks_[i] = jumpPlace(i);
    }

    // Where the ease really jumps near a reported discontinuity: k/n for steps(n) is rounded,
    // and floor(t n) can change an ulp beside it. The first double within 8 ulps whose value
    // is nearer the right-hand limit than the left one; the reported place if none is.
    double jumpPlace(std::size_t i) const {
        const double x = breaks_[i];
        const double left = at(x - inset(i - 1, i)), right = at(x + inset(i, i + 1));
        if (!(std::fabs(right - left) > 0.25 * tolerance_)) return x;
        double t = x;
        for (int k = 0; k < 8; ++k) t = std::nextafter(t, -1.0);
        for (int k = 0; k <= 16; ++k, t = std::nextafter(t, 2.0)) {
            if (!(t > breaks_[i - 1] && t < breaks_[i + 1])) continue;
            const double v = at(t);
            if (std::fabs(v - right) < std::fabs(v - left)) return t;
        }
        return x;
    }

    // linear() carries numbers of order 1: an ease whose values run far outside [0, 1] (a
    // cubic-bezier() with y1 = 1e300) cannot be exported within a distance tolerance.
    void checkValues() const {
        for (int i = 0; i <= 1024; ++i) {
            const double v = at(i / 1024.0);
            if (!(std::fabs(v) <= kCssMaxValue))
                fail(kFn, ": the ease reaches s = ", v, " at t = ", i / 1024.0, "; linear() exports values within [-",
                     kCssMaxValue, ", ", kCssMaxValue, "]");
        }
    }

    // 2. Greedy stops per piece, a double stop at each jump.
    void greedyStops() {
        const std::size_t nb = breaks_.size();
        raw_ = {{0.0, at(0.0)}};
        const double start = at(inset(0, 1));
        if (endJump(0.0, 1.0, start)) {
            raw_.push_back({0.0, start});
            jumps_.push_back(0.0);
        }
        for (std::size_t i = 0; i + 1 < nb; ++i) {
            const double b = breaks_[i + 1];
            double fb = at(b - inset(i, i + 1));
            const bool last = i + 2 == nb;
            if (last && !endJump(1.0, -1.0, fb)) fb = at(1.0);
            greedyPiece(breaks_[i], b, fb);
            if (!last) {
                const double right = at(b + inset(i + 1, i + 2));
                if (right != fb) {
                    raw_.push_back({b, right});
                    jumps_.push_back(b);
                }
            } else if (fb != at(1.0)) {
                raw_.push_back({1.0, at(1.0)});
                jumps_.push_back(1.0);
            }
        }
        // An interior discontinuity without a jump leaves two equal stops: keep one.
        std::vector<Stop> u;
        for (const Stop& st : raw_)
            if (u.empty() || st.t != u.back().t || st.s != u.back().s) u.push_back(st);
        raw_.swap(u);
        for (double j : jumps_) jumpText_.push_back(exactPercent(j));  // the same in every attempt
    }

    // 3. Print with `digits` digits, parse the printed text back as CSS does and measure it.
    // Only the exact input of a jump is not measured (its value is a convention). With
    // `giveUpEarly` the measure stops at the first error above the tolerance (that attempt
    // fails anyway; its maxError is then only a lower bound).
    Attempt attempt(int digits, bool giveUpEarly) const {
        Attempt A;
        const std::size_t n = raw_.size();
        A.result.css = print(digits);
        const CssLinearFunction css(A.result.css);
        const std::vector<double>& T = css.inputs();
        const std::vector<double>& S = css.outputs();
        // Not measured: a jump's input, and where no text reads back as it exactly, the ulps
        // between it and its printed input (the value there is the same convention). In
        // increasing order, as the stops are.
        std::vector<std::pair<double, double>> windows;
        for (std::size_t k = 0; k < n; ++k)
            if (isJump(raw_[k].t)) windows.emplace_back(std::min(raw_[k].t, T[k]), std::max(raw_[k].t, T[k]));
        auto measured = [&](double t) {
            if (!(t >= 0.0 && t <= 1.0)) return false;
            // The last window starting at or before t.
            auto w = std::upper_bound(windows.begin(), windows.end(), t,
                                      [](double x, const std::pair<double, double>& win) { return x < win.first; });
            for (int back = 0; back < 2 && w != windows.begin(); ++back) {
                --w;
                if (t >= w->first && t <= w->second) return false;
            }
            return true;
        };
        auto err = [&](double t) { return std::fabs(at(t) - css(t)); };
        double maxErr = 0.0;
        auto probe = [&](double t) {
            if (measured(t)) maxErr = std::max(maxErr, err(t));
        };
        auto failed = [&] { return giveUpEarly && maxErr > tolerance_; };
        auto finish = [&] {
            for (std::size_t k = 0; k < n; ++k) A.result.stops.emplace_back(T[k], S[k]);
            A.result.maxError = maxErr;
            return A;
        };
        for (std::size_t k = 0; k + 1 < n; ++k) {
            if (!(T[k + 1] > T[k])) continue;
            // The ease against the printed chord, strictly inside the printed interval.
            const double lo = std::nextafter(T[k], 2.0), hi = std::nextafter(T[k + 1], -1.0);
            if (hi > lo) {
                auto f = [&](double t) { return at(t); };
                const Worst w = chordError(f, lo, css(lo), hi, css(hi));
                if (measured(w.t)) {
                    maxErr = std::max(maxErr, w.err);
                    if (w.err > tolerance_) A.bad.push_back({k, w});
                }
                probe(lo);
                probe(hi);
            }
            probe(0.5 * (T[k] + T[k + 1]));
            if (failed()) return finish();
        }
        for (std::size_t k = 0; k < n; ++k) {
            probe(T[k]);
            // Between a stop's printed and its computed input (a jump printed off its place).
            if (T[k] != raw_[k].t) {
                probe(0.5 * (T[k] + raw_[k].t));
                probe(std::nextafter(raw_[k].t, T[k]));
            }
        }
        for (int i = 0; i <= 4096; ++i) probe(i / 4096.0);
        return finish();
    }

    // The digits that keep every printed chord within the tolerance by a bound on rounding:
    // each stop moves by at most half a unit of its last printed digit, in s and (times the
    // steeper adjacent chord's slope) in t, and that must fit in the margin its chords left
    // (tolerance - their error). A first guess for the measure, which decides.
    int predictedDigits() const {
        const std::size_t n = raw_.size();
        auto halfUnit = [](double v, int digits) {  // half a unit of the last of `digits` digits
            return v == 0.0 ? 0.0 : 0.5 * std::pow(10.0, std::floor(std::log10(std::fabs(v))) - digits + 1);
        };
        auto slope = [&](std::size_t k) {  // of the chord from stop k to k + 1
            const double dt = raw_[k + 1].t - raw_[k].t;
            return dt > 0.0 ? std::fabs(raw_[k + 1].s - raw_[k].s) / dt : 0.0;
        };
        int need = 6;
        for (std::size_t k = 0; k < n; ++k) {
            const double errBefore = k > 0 ? raw_[k].err : 0.0, errAfter = k + 1 < n ? raw_[k + 1].err : 0.0;
            const double margin = tolerance_ - std::max(errBefore, errAfter);
            if (!(margin > 0.0)) return 17;
            const double steep = std::max(k > 0 ? slope(k - 1) : 0.0, k + 1 < n ? slope(k) : 0.0);
            const bool movesT = k != 0 && k + 1 != n && !isJump(raw_[k].t);  // the ends and jumps print exactly
            while (need < 17) {
                // cssNumber also flushes |s| below 0.5e-(digits + 2) to 0.
                const double ds = std::max(halfUnit(raw_[k].s, need), 0.5 * std::pow(10.0, -(need + 2)));
                const double dt = movesT ? halfUnit(100.0 * raw_[k].t, need) / 100.0 : 0.0;
                if (ds + steep * dt <= margin) break;
                ++need;
            }
        }
        return need;
    }

    // 17 digits do not suffice: a stop at the worst point of each failing interval. False when
    // there is nothing left to split.
    bool splitFailing(const Attempt& best) {
        std::vector<Stop> next;
        std::size_t b = 0;
        for (std::size_t k = 0; k < raw_.size(); ++k) {
            next.push_back(raw_[k]);
            for (; b < best.bad.size() && best.bad[b].interval == k; ++b) {
                const double t = best.bad[b].w.t;
                if (k + 1 < raw_.size() && t > raw_[k].t && t < raw_[k + 1].t && t > next.back().t)
                    next.push_back({t, at(t), -1.0});
            }
        }
        if (next.size() == raw_.size()) return false;
        if (next.size() > kCssMaxStops) tooMany(next.size());
        // The chord errors of the intervals on either side of each new stop.
        auto f = [&](double t) { return at(t); };
        auto chord = [&](std::size_t j) { return chordError(f, next[j - 1].t, next[j - 1].s, next[j].t, next[j].s).err; };
        for (std::size_t j = 1; j < next.size(); ++j)
            if (next[j].err < 0.0) {
                next[j].err = chord(j);
                if (j + 1 < next.size() && next[j + 1].err >= 0.0) next[j + 1].err = chord(j + 1);
            }
        raw_.swap(next);
        return true;
    }

private:
    static constexpr const char* kFn = "toCssLinear";
    // Samples per chord while choosing stops (then refined at the worst): the measure of the
    // printed text samples 64 and splits what this misses.
    static constexpr int kGreedySamples = 16;

    // 1e-11 inside piece [breaks[i], breaks[j]].
    double inset(std::size_t i, std::size_t j) const { return std::min(1e-11, 0.25 * (breaks_[j] - breaks_[i])); }

    // A jump at an end that discontinuities() does not list (steps() jump at 1): the one-sided
    // limit differs from the end value by about the same at 1e-11 and 1e-13 inside. A steep but
    // continuous end (a vertical tangent, s ~ sqrt(t)) differs ten times less at 1e-13.
    bool endJump(double end, double dir, double limit) const {
        const double d11 = at(end + dir * 1e-11) - at(end), d13 = at(end + dir * 1e-13) - at(end);
        return std::fabs(d11) > 0.25 * tolerance_ && std::fabs(d13) > 0.5 * std::fabs(d11) &&
               std::fabs(limit - at(end)) > 0.25 * tolerance_;
    }

    // The stops of piece [a, b] after raw_.back() (its left limit), up to (b, fb): from each
    // stop the farthest next one whose chord keeps 0.99 tolerance (to within 4 % of the
    // step). The next step is predicted from the last one, the chord error of a smooth ease
    // growing as the square of the step, and safeguarded by a bracket [ok, bad] that falls
    // back to bisection: a handful of chord checks per stop, however many stops.
    void greedyPiece(double a, double b, double fb) {
        const double greedyTol = 0.99 * tolerance_;
        // f on the piece: the limits at its ends, s(t) inside.
        const double fa = raw_.back().s;
        auto f = [&](double t) { return t <= a ? fa : (t >= b ? fb : at(t)); };
        double ta = a, sa = fa;
        double step = b - a;  // the guess: the whole piece first
        while (true) {
            if (raw_.size() > kCssMaxStops) tooMany(raw_.size());
            double ok = ta, okErr = 0.0, bad = HUGE_VAL;
            double t = std::min(ta + step, b);
            for (int it = 0; it < 200; ++it) {
                const double e = chordError(f, ta, sa, t, f(t), kGreedySamples).err;
                if (e <= greedyTol) {
                    ok = t;
                    okErr = e;
                    // Far enough: the whole rest of the piece, or an error near the target.
                    if (t == b || e >= 0.92 * greedyTol) break;
                } else {
                    bad = t;
                }
                // Done when the bracket is within 4 % of the step (or a few ulps of t: a steep
                // end, s ~ sqrt(t), needs its first stop within 1e-11 of it at tolerance 1e-6).
                const double width = bad - ok;
                if (bad < HUGE_VAL && (width <= 0.04 * (ok - ta) ||
                                       width <= 4.0 * std::numeric_limits<double>::epsilon() * bad + 1e-300))
                    break;
                // Model: e ~ h^2, aim at 0.96 of the tolerance, at most 4x longer or 16x shorter.
                const double h = t - ta;
                double next = e > 0.0 ? h * std::sqrt(0.96 * greedyTol / e) : 4.0 * h;
                next = ta + std::min(std::max(next, h / 16.0), 4.0 * h);
                if (!(next > ok && next < bad)) next = bad == HUGE_VAL ? ta + 4.0 * (ok - ta) : 0.5 * (ok + bad);
                t = std::min(next, b);
                if (!(t > ok && t < bad)) break;  // nothing left between them
            }
            if (ok == b) {
                raw_.push_back({b, fb, okErr});
                return;
            }
            if (!(ok > ta)) {
                // Forced progress by the smallest step tried; the measure splits if needed.
                ok = bad;
                okErr = chordError(f, ta, sa, ok, f(ok), kGreedySamples).err;
            }
            // The next guess: this step, corrected by the model towards the target error.
            step = (ok - ta) * (okErr > 0.0 ? std::min(std::max(std::sqrt(0.96 * greedyTol / okErr), 0.25), 4.0) : 4.0);
            ta = ok;
            sa = f(ok);
            raw_.push_back({ta, sa, okErr});
        }
    }

    bool isJump(double t) const { return std::binary_search(jumps_.begin(), jumps_.end(), t); }  // jumps_ is sorted
    const std::string& jumpText(double t) const {
        return jumpText_[static_cast<std::size_t>(std::lower_bound(jumps_.begin(), jumps_.end(), t) - jumps_.begin())];
    }

    std::string print(int digits) const {
        const std::size_t n = raw_.size();
        std::string text = "linear(";
        for (std::size_t k = 0; k < n; ++k) {
            if (k) text += ", ";
            text += cssNumber(raw_[k].s, digits);
            if (k != 0 && k + 1 != n)
                text += " " + (isJump(raw_[k].t) ? jumpText(raw_[k].t) : cssPercent(raw_[k].t, digits)) + "%";
        }
        text += ")";
        return text;
    }

    const DistanceTime& ease_;
    const double tolerance_;
    std::vector<double> breaks_;  // piece ends
    std::vector<double> jumps_;   // inputs where linear() has a double stop, increasing
    std::vector<std::string> jumpText_;  // exactPercent of each
    std::vector<Stop> raw_;       // the stops, unrounded
};

}  // namespace

CssLinear toCssLinear(const DistanceTime& ease, double tolerance) {
    const char* fn = "toCssLinear";
    detail::requirePositive(tolerance, fn, "tolerance");
    if (tolerance < kCssMinTolerance || tolerance > kCssMaxTolerance)
        fail(fn, ": tolerance must be in [", exactNumber(kCssMinTolerance), ", ", exactNumber(kCssMaxTolerance), "] (got ",
             exactNumber(tolerance), "); below it an export needs more stops than a style sheet should carry");
    LinearExport ex(ease, tolerance);
    ex.findPieces();
    ex.checkValues();
    ex.greedyStops();
    // 3. Print, measure, and refine until the printed text keeps the bound: from one digit
    // fewer than the rounding bound predicts (the bound is pessimistic; failing attempts stop
    // at their first bad interval), more digits up to 17, and if 17 do not suffice a stop in
    // each failing interval.
    LinearExport::Attempt best;
    for (int round = 0; round < 30; ++round) {
        for (int digits = std::max(6, ex.predictedDigits() - 1); digits <= 17; ++digits) {
            LinearExport::Attempt A = ex.attempt(digits, digits < 17);
            if (A.result.maxError <= tolerance) return A.result;
            if (digits == 17) best = std::move(A);
        }
        if (!ex.splitFailing(best)) break;
    }
    // An ease that is not continuous between its reported discontinuities: no export keeps
    // the promise, so none is returned.
    fail(fn, ": no linear() within tolerance ", exactNumber(tolerance), " found (error ", best.result.maxError,
         " remains); the ease may jump where discontinuities() does not say");
}

std::optional<std::string> toCssCubicBezier(const DistanceTime& ease) {
    const auto c = ease.cubicBezier();
    if (!c) return std::nullopt;
    return "cubic-bezier(" + exactNumber((*c)[0]) + ", " + exactNumber((*c)[1]) + ", " + exactNumber((*c)[2]) +
           ", " + exactNumber((*c)[3]) + ")";
}

std::string svgPath(const Curve& curve, int digits) {
    const char* fn = "svgPath";
    if (curve.dim() != 2) fail(fn, ": curve must be 2D (got dim ", curve.dim(), ")");
    if (curve.degree() < 1 || curve.degree() > 3)
        fail(fn, ": curve must have degree 1, 2 or 3 for L, Q or C commands (got degree ", curve.degree(), ")");
    if (digits < 1 || digits > 17) fail(fn, ": digits must lie in [1, 17] (got ", digits, ")");
    const char cmd = curve.degree() == 1 ? 'L' : (curve.degree() == 2 ? 'Q' : 'C');
    auto xy = [&](const glm::dvec3& p) { return formatNumber(p.x, digits) + " " + formatNumber(p.y, digits); };
    std::string s;
    glm::dvec3 end(0.0);
    const double gap = 1e-12 * std::max(curve.sizeScale(), 1e-300);
    for (int i = 0; i < curve.segments(); ++i) {
        const auto b = curve.bezierControlPoints(i);
        if (i == 0 || std::fabs(b[0].x - end.x) + std::fabs(b[0].y - end.y) > gap) {
            if (i) s += " ";
            s += "M " + xy(b[0]);  // a new subpath where the curve has a gap
        }
        s += " ";
        s += cmd;
        for (std::size_t k = 1; k < b.size(); ++k) s += " " + xy(b[k]);
        end = b.back();
    }
    return s;
}

}  // namespace inbetween
