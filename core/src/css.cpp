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

double parse(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

// A linear() number: `digits` significant digits, and 0 below 10^-(digits + 2) (the values are
// fractions of order 1; the measure checks that this, too, keeps the bound).
std::string cssNumber(double v, int digits) {
    return std::fabs(v) < 0.5 * std::pow(10.0, -(digits + 2)) ? "0" : formatNumber(v, digits);
}

}  // namespace

CssLinear toCssLinear(const DistanceTime& ease, double tolerance) {
    const char* fn = "toCssLinear";
    if (!(tolerance >= kCssMinTolerance && tolerance <= kCssMaxTolerance))
        fail(fn, ": tolerance must be in [", kCssMinTolerance, ", ", kCssMaxTolerance, "] (got ", tolerance, ")");
    auto at = [&](double t) { return ease.at(std::min(std::max(t, 0.0), 1.0)); };

    // 1. Breakpoints and jumps.
    std::vector<double> breaks{0.0};
    {
        std::vector<double> d = ease.discontinuities();
        std::sort(d.begin(), d.end());
        for (double x : d)
            if (std::isfinite(x) && x > breaks.back() && x < 1.0) breaks.push_back(x);
        breaks.push_back(1.0);
    }
    const std::size_t nb = breaks.size();
    auto inset = [&](std::size_t i, std::size_t j) {  // 1e-11 inside piece [breaks[i], breaks[j]]
        return std::min(1e-11, 0.25 * (breaks[j] - breaks[i]));
    };
    std::vector<double> jumps;  // where the measure looks away
    std::vector<Stop> raw{{0.0, at(0.0)}};
    const double start = at(inset(0, 1));
    if (std::fabs(start - raw[0].s) > 0.25 * tolerance) {
        raw.push_back({0.0, start});
        jumps.push_back(0.0);
    }
    const double greedyTol = 0.99 * tolerance;
    for (std::size_t i = 0; i + 1 < nb; ++i) {
        const double a = breaks[i], b = breaks[i + 1];
        double fb = at(b - inset(i, i + 1));
        const bool last = i + 2 == nb;
        if (last && std::fabs(at(1.0) - fb) <= 0.25 * tolerance) fb = at(1.0);
        // f on the piece: the limits at its ends, s(t) inside.
        const double fa = raw.back().s;
        auto f = [&](double t) { return t <= a ? fa : (t >= b ? fb : at(t)); };
        double ta = a, sa = fa;
        for (int guard = 0; guard < 1000000; ++guard) {
            if (chordError(f, ta, sa, b, fb).err <= greedyTol) {
                raw.push_back({b, fb});
                break;
            }
            double lo = ta, hi = b;
            while (hi - lo > 1e-7 * (b - a)) {
                const double mid = 0.5 * (lo + hi);
                if (chordError(f, ta, sa, mid, f(mid)).err <= greedyTol) lo = mid;
                else hi = mid;
            }
            if (!(lo > ta)) lo = hi;  // forced progress; the measure below splits if needed
            ta = lo;
            sa = f(lo);
            raw.push_back({ta, sa});
        }
        if (!last) {
            const double right = at(b + inset(i + 1, i + 2));
            if (right != fb) {
                raw.push_back({b, right});
                jumps.push_back(b);
            }
        } else if (fb != at(1.0)) {
            raw.push_back({1.0, at(1.0)});
            jumps.push_back(1.0);
        }
    }
    // An interior discontinuity without a jump leaves two equal stops: keep one.
    {
        std::vector<Stop> u;
        for (const Stop& s : raw)
            if (u.empty() || s.t != u.back().t || s.s != u.back().s) u.push_back(s);
        raw.swap(u);
    }

    auto excluded = [&](double t) {
        for (double d : jumps)
            if (std::fabs(t - d) < 1e-12) return true;
        return false;
    };

    // 3. Round, measure, and refine until the printed stops keep the bound.
    struct Bad {
        std::size_t interval;
        Worst w;
    };
    struct Attempt {
        CssLinear result;
        std::vector<Bad> bad;
    };
    auto attempt = [&](int digits) {
        Attempt A;
        const std::size_t n = raw.size();
        std::vector<Stop> R(n);
        std::vector<std::string> sText(n), tText(n);
        for (std::size_t k = 0; k < n; ++k) {
            sText[k] = cssNumber(raw[k].s, digits);
            tText[k] = cssNumber(100.0 * raw[k].t, digits);
            R[k] = {parse(tText[k]) / 100.0, parse(sText[k])};
        }
        R.front().t = 0.0;  // printed without an input: 0% and 100%
        R.back().t = 1.0;
        // The CSS function: on [T_k, T_k+1) the chord; equal inputs: the later stop wins.
        auto css = [&](double t) {
            const auto it = std::upper_bound(R.begin(), R.end(), t, [](double v, const Stop& q) { return v < q.t; });
            if (it == R.begin()) return R.front().s;
            const std::size_t k = static_cast<std::size_t>(it - R.begin()) - 1;
            if (k + 1 >= n) return R.back().s;
            return R[k].s + (R[k + 1].s - R[k].s) * (t - R[k].t) / (R[k + 1].t - R[k].t);
        };
        double maxErr = 0.0;
        auto probe = [&](double t) {
            if (t < 0.0 || t > 1.0 || excluded(t)) return;
            maxErr = std::max(maxErr, std::fabs(at(t) - css(t)));
        };
        for (std::size_t k = 0; k + 1 < n; ++k) {
            if (!(R[k + 1].t > R[k].t)) continue;
            const Worst w = chordError(at, R[k].t, R[k].s, R[k + 1].t, R[k + 1].s);
            if (!excluded(w.t)) {
                maxErr = std::max(maxErr, w.err);
                if (w.err > tolerance) A.bad.push_back({k, w});
            }
            probe(0.5 * (R[k].t + R[k + 1].t));
        }
        for (std::size_t k = 0; k < n; ++k) {
            probe(R[k].t);
            if (R[k].t != raw[k].t) probe(0.5 * (R[k].t + raw[k].t));
        }
        for (int i = 0; i <= 4096; ++i) probe(i / 4096.0);
        std::string text = "linear(";
        for (std::size_t k = 0; k < n; ++k) {
            if (k) text += ", ";
            text += sText[k];
            if (k != 0 && k + 1 != n) text += " " + tText[k] + "%";
        }
        text += ")";
        A.result.css = std::move(text);
        for (const Stop& q : R) A.result.stops.emplace_back(q.t, q.s);
        A.result.maxError = maxErr;
        return A;
    };

    Attempt best;
    for (int round = 0; round < 30; ++round) {
        for (int digits = 6; digits <= 17; ++digits) {
            Attempt A = attempt(digits);
            if (A.result.maxError <= tolerance) return A.result;
            if (digits == 17) best = std::move(A);
        }
        // 17 digits do not suffice: split the failing intervals at their worst points.
        std::vector<Stop> next;
        std::size_t b = 0;
        for (std::size_t k = 0; k < raw.size(); ++k) {
            next.push_back(raw[k]);
            for (; b < best.bad.size() && best.bad[b].interval == k; ++b) {
                const double t = best.bad[b].w.t;
                if (k + 1 < raw.size() && t > raw[k].t && t < raw[k + 1].t) next.push_back({t, at(t)});
            }
        }
        if (next.size() == raw.size()) break;  // nothing left to split
        raw.swap(next);
    }
    // Not reached in practice (an ease that is not continuous between its reported
    // discontinuities): the error reached is reported as it is, above the tolerance.
    return best.result;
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
