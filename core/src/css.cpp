// SPDX-License-Identifier: MIT
// Exporting speed control to CSS / SVG: linear(), cubic-bezier(), path(). See css.hpp.
//
// toCssLinear, step by step:
// 1. Pieces. The ease is continuous between its discontinuities() (and the ends, where a jump
//    is detected by comparing s(0) with s(0+) and s(1-) with s(1)). Each jump becomes a
//    double stop (two stops at the same input, the CSS linear() way to jump); the limits are
//    evaluated 1e-11 inside the pieces.
// 2. Greedy stops per piece: from the current stop t_a, the farthest t_b (tried whole, then by
//    binary search) whose chord stays within 0.99 tolerance of s(t) at 64 samples in between,
//    the worst of them refined by golden-section search. Every stop lies on the graph.
// 3. Rounding: numbers are printed with 6 significant digits (percentages for the inputs);
//    the printed stops are parsed back and their error measured: 64 samples per interval
//    refined around the worst, a 4097-point grid, the midpoints between stops, the stops
//    themselves and the points between each stop and its rounded input (where a rounded jump
//    would show). Points within 1e-12 of a jump are skipped: the value at the jump itself is a
//    convention. If the error exceeds the tolerance, more digits (up to 17); if 17 digits do
//    not suffice, the failing intervals get a stop at their worst point and it starts again.
//    maxError is the error measured for the stops that are returned.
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
    std::snprintf(buf, sizeof buf, "%.*f", std::max(0, digits - 1 - e), v);
    std::string s(buf);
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
    for (int it = 0; it < 40 && hi - lo > 1e-15; ++it) {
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
    }

    // 3. Print with `digits` digits, parse the printed text back as CSS does and measure it.
    // Only the exact input of a jump is not measured (its value is a convention).
    Attempt attempt(int digits) const {
        Attempt A;
        const std::size_t n = raw_.size();
        A.result.css = print(digits);
        const CssLinearFunction css(A.result.css);
        const std::vector<double>& T = css.inputs();
        const std::vector<double>& S = css.outputs();
        // Not measured: a jump's input, and where no text reads back as it exactly, the ulps
        // between it and its printed input (the value there is the same convention).
        std::vector<std::pair<double, double>> windows;
        for (std::size_t k = 0; k < n; ++k)
            if (isJump(raw_[k].t)) windows.emplace_back(std::min(raw_[k].t, T[k]), std::max(raw_[k].t, T[k]));
        auto measured = [&](double t) {
            if (!(t >= 0.0 && t <= 1.0)) return false;
            for (const auto& [lo, hi] : windows)
                if (t >= lo && t <= hi) return false;
            return true;
        };
        auto err = [&](double t) { return std::fabs(at(t) - css(t)); };
        double maxErr = 0.0;
        auto probe = [&](double t) {
            if (measured(t)) maxErr = std::max(maxErr, err(t));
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
        for (std::size_t k = 0; k < n; ++k) A.result.stops.emplace_back(T[k], S[k]);
        A.result.maxError = maxErr;
        return A;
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
                if (k + 1 < raw_.size() && t > raw_[k].t && t < raw_[k + 1].t) next.push_back({t, at(t)});
            }
        }
        if (next.size() == raw_.size()) return false;
        if (next.size() > kCssMaxStops) tooMany(next.size());
        raw_.swap(next);
        return true;
    }

private:
    static constexpr const char* kFn = "toCssLinear";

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
    // stop the farthest next one whose chord keeps 0.99 tolerance.
    void greedyPiece(double a, double b, double fb) {
        const double greedyTol = 0.99 * tolerance_;
        // f on the piece: the limits at its ends, s(t) inside.
        const double fa = raw_.back().s;
        auto f = [&](double t) { return t <= a ? fa : (t >= b ? fb : at(t)); };
        double ta = a, sa = fa;
        while (true) {
            if (raw_.size() > kCssMaxStops) tooMany(raw_.size());
            if (chordError(f, ta, sa, b, fb).err <= greedyTol) {
                raw_.push_back({b, fb});
                return;
            }
            // Binary search down to a few ulps of t: a steep end (s ~ sqrt(t)) needs its first
            // stop within 1e-11 of it at tolerance 1e-6.
            double lo = ta, hi = b;
            while (hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::fabs(hi))) {
                const double mid = 0.5 * (lo + hi);
                if (chordError(f, ta, sa, mid, f(mid)).err <= greedyTol) lo = mid;
                else hi = mid;
            }
            if (!(lo > ta)) lo = hi;  // forced progress; the measure below splits if needed
            ta = lo;
            sa = f(lo);
            raw_.push_back({ta, sa});
        }
    }

    bool isJump(double t) const { return std::find(jumps_.begin(), jumps_.end(), t) != jumps_.end(); }

    std::string print(int digits) const {
        const std::size_t n = raw_.size();
        std::string text = "linear(";
        for (std::size_t k = 0; k < n; ++k) {
            if (k) text += ", ";
            text += cssNumber(raw_[k].s, digits);
            if (k != 0 && k + 1 != n)
                text += " " + (isJump(raw_[k].t) ? exactPercent(raw_[k].t) : cssPercent(raw_[k].t, digits)) + "%";
        }
        text += ")";
        return text;
    }

    const DistanceTime& ease_;
    const double tolerance_;
    std::vector<double> breaks_;  // piece ends
    std::vector<double> jumps_;   // inputs where linear() has a double stop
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
    // 3. Print, measure, and refine until the printed text keeps the bound.
    LinearExport::Attempt best;
    for (int round = 0; round < 30; ++round) {
        for (int digits = 6; digits <= 17; ++digits) {
            LinearExport::Attempt A = ex.attempt(digits);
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
