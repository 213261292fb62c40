// SPDX-License-Identifier: MIT
// SVG path data. See svgpath.hpp.
//
// parseSvgPath is one pass over the text (a hand-written scanner for the path grammar of
// SVG 2, section 9.3.9, with SVG 1.1's error rule: anything the grammar does not allow is an
// error), then, only when the path has arcs, a second pass that replaces each arc by cubics:
// the arc tolerance is relative to the whole path's size, which is known only at the end.
//
// Arcs: the endpoint parametrization is converted to the centre one (SVG implementation notes
// B.2.4, radii scaled up when they cannot reach, B.2.5), then split into n equal pieces, each
// the standard cubic of a circular arc of angle delta (inner control points at
// k = 4/3 tan(delta / 4) along the tangents) mapped by the ellipse's affine map. The cubic of
// a unit circular arc of angle delta stays within (2/27) sin^6(delta/4) / cos^2(delta/4) of
// the circle (measured; the bound used, twice that, is safe), and the affine map stretches
// distances by at most max(rx, ry), so n is the least with
// max(rx, ry) (4/27) sin^6(delta/4) / cos^2(delta/4) <= tolerance for delta = sweep / n.
#include "inbetween/svgpath.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>

#include "constants.hpp"
#include "check.hpp"
#include "svgpath_internal.hpp"

namespace inbetween {

using detail::fail;
using detail::kPi;
using glm::dvec2;

namespace {

constexpr std::size_t kMaxLength = std::size_t(1) << 28;
constexpr int kMaxArcPieces = 1024;

inline bool isWsp(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }
inline bool isDigit(char c) { return c >= '0' && c <= '9'; }

// Powers of ten that are exact doubles (Clinger's fast path).
constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

struct Arc {
    std::size_t subpath, segment;  // where its placeholder (degree 0) sits
    dvec2 from, to;
    double rx, ry, phi;
    bool large, sweep;
};

class Parser {
public:
    Parser(const std::string& d, const char* fn) : s_(d.data()), n_(d.size()), fn_(fn) {}

    std::vector<SvgSubpath> run(std::vector<Arc>& arcs, dvec2& lo, dvec2& hi);

private:
    [[noreturn]] void error(const char* expected) const {
        char what[32];
        if (i_ >= n_) std::snprintf(what, sizeof what, "the end");
        else if (static_cast<unsigned char>(s_[i_]) >= 0x20 && static_cast<unsigned char>(s_[i_]) < 0x7f)
            std::snprintf(what, sizeof what, "'%c'", s_[i_]);
        else std::snprintf(what, sizeof what, "byte 0x%02x", static_cast<unsigned char>(s_[i_]));
        fail(fn_, ": d has ", what, " at offset ", i_, " where ", expected, " was expected");
    }
    void skipWsp() {
        while (i_ < n_ && isWsp(s_[i_])) ++i_;
    }
    // Between two arguments: whitespace, at most one comma.
    void skipCommaWsp() {
        skipWsp();
        if (i_ < n_ && s_[i_] == ',') {
            ++i_;
            skipWsp();
        }
    }
    bool numberStarts() const {
        if (i_ >= n_) return false;
        const char c = s_[i_];
        return isDigit(c) || c == '-' || c == '+' || c == '.';
    }
    double number();
    bool flag() {
        if (i_ < n_ && (s_[i_] == '0' || s_[i_] == '1')) return s_[i_++] == '1';
        error("an arc flag (0 or 1)");
    }
    // After a full set of arguments: true if another set follows (implicit repeat).
    bool moreArguments() {
        skipWsp();
        if (i_ < n_ && s_[i_] == ',') {
            ++i_;
            skipWsp();
            if (!numberStarts()) error("a number");
            return true;
        }
        return numberStarts();
    }
    dvec2 pair() {
        const double x = number();
        skipCommaWsp();
        return {x, number()};
    }

    // k coordinate pairs, each relative to base, comma-whitespace between them.
    void points(dvec2* p, int k, const dvec2& base) {
        for (int j = 0; j < k; ++j) {
            if (j > 0) skipCommaWsp();
            p[j] = base + pair();
        }
    }
    // C S Q T: a Bezier segment of `degree`. The smooth forms (S, T) do not write their first
    // control point: it is the previous segment's last control point reflected about the
    // current point when that segment was of the same family (`continues`), else the current
    // point. lastControl becomes this segment's last control point.
    void bezierTo(int degree, bool smooth, bool continues, const dvec2& base, dvec2& lastControl) {
        dvec2 p[3];
        const int given = smooth ? 1 : 0;
        if (smooth) p[0] = continues ? 2.0 * cur_ - lastControl : cur_;
        points(p + given, degree - given, base);
        segment(degree, p);
        lastControl = p[degree - 2];
    }

    void track(const dvec2& p) {
        lo_ = dvec2(std::min(lo_.x, p.x), std::min(lo_.y, p.y));
        hi_ = dvec2(std::max(hi_.x, p.x), std::max(hi_.y, p.y));
    }
    SvgSubpath& open() {  // the subpath being drawn; a new one at the last start after Z
        if (!open_) {
            out_.emplace_back();
            out_.back().points.push_back(start_);
            open_ = true;
        }
        return out_.back();
    }
    void segment(int degree, const dvec2* p) {
        SvgSubpath& sp = open();
        sp.degrees.push_back(static_cast<unsigned char>(degree));
        for (int k = 0; k < degree; ++k) {
            sp.points.push_back(p[k]);
            track(p[k]);
        }
        cur_ = p[degree - 1];
    }

    const char* s_;
    std::size_t n_;
    const char* fn_;
    std::size_t i_ = 0;
    std::vector<SvgSubpath> out_;
    dvec2 cur_{0.0}, start_{0.0};
    dvec2 lo_{std::numeric_limits<double>::infinity()}, hi_{-std::numeric_limits<double>::infinity()};
    bool open_ = false;
};

double Parser::number() {
    const std::size_t begin = i_;
    bool negative = false;
    if (i_ < n_ && (s_[i_] == '+' || s_[i_] == '-')) negative = s_[i_++] == '-';
    std::uint64_t mantissa = 0;
    int significant = 0, exp10 = 0;
    bool any = false, exact = true;
    while (i_ < n_ && isDigit(s_[i_])) {
        const int dgt = s_[i_++] - '0';
        any = true;
        if (mantissa == 0 && dgt == 0) continue;
        if (significant < 19) {
            mantissa = mantissa * 10 + static_cast<std::uint64_t>(dgt);
            ++significant;
        } else {
            ++exp10;
            if (dgt != 0) exact = false;
        }
    }
    if (i_ < n_ && s_[i_] == '.') {
        ++i_;
        while (i_ < n_ && isDigit(s_[i_])) {
            const int dgt = s_[i_++] - '0';
            any = true;
            if (mantissa == 0 && dgt == 0) {
                --exp10;
                continue;
            }
            if (significant < 19) {
                mantissa = mantissa * 10 + static_cast<std::uint64_t>(dgt);
                ++significant;
                --exp10;
            } else if (dgt != 0) {
                exact = false;
            }
        }
    }
    if (!any) {
        i_ = begin;
        error("a number");
    }
    if (i_ < n_ && (s_[i_] == 'e' || s_[i_] == 'E')) {
        std::size_t j = i_ + 1;
        bool eneg = false;
        if (j < n_ && (s_[j] == '+' || s_[j] == '-')) eneg = s_[j++] == '-';
        if (j < n_ && isDigit(s_[j])) {
            int e = 0;
            while (j < n_ && isDigit(s_[j])) {
                if (e < 100000) e = e * 10 + (s_[j] - '0');
                ++j;
            }
            exp10 += eneg ? -e : e;
            i_ = j;
        }
    }
    double v;
    if (mantissa == 0) {
        v = 0.0;
    } else if (exact && mantissa <= (std::uint64_t(1) << 53) && exp10 >= -22 && exp10 <= 22) {
        const double m = static_cast<double>(mantissa);  // exact, as is the power: one rounding
        v = exp10 < 0 ? m / kPow10[-exp10] : m * kPow10[exp10];
    } else {
        // Rare (more than 15-16 digits, or a large exponent): the C library rounds correctly.
        const std::string text(s_ + begin, i_ - begin);
        v = std::strtod(text.c_str(), nullptr);  // the sign is in the text
        negative = false;
    }
    if (!std::isfinite(v)) {
        i_ = begin;
        error("a number within double range");
    }
    return negative ? -v : v;
}

std::vector<SvgSubpath> Parser::run(std::vector<Arc>& arcs, dvec2& lo, dvec2& hi) {
    skipWsp();
    if (i_ < n_ && s_[i_] != 'M' && s_[i_] != 'm') error("a moveto (M or m)");
    dvec2 lastCubic{0.0}, lastQuad{0.0};  // the previous C/S and Q/T control points
    bool cubicBefore = false, quadBefore = false;
    while (i_ < n_) {
        const char c = s_[i_];
        const bool rel = c >= 'a' && c <= 'z';
        const char cmd = rel ? static_cast<char>(c - 32) : c;
        if (!std::strchr("MLHVCSQTAZ", cmd) || cmd == 0) error("a command letter");
        ++i_;
        skipWsp();
        if (cmd == 'Z') {
            if (open_) {
                SvgSubpath& sp = out_.back();
                if (cur_ != start_) {
                    sp.degrees.push_back(1);
                    sp.points.push_back(start_);
                }
                sp.closed = true;
                open_ = false;
            }
            cur_ = start_;
            cubicBefore = quadBefore = false;
            continue;
        }
        bool first = true;
        do {
            const dvec2 base = rel ? cur_ : dvec2(0.0);
            bool cubicNow = false, quadNow = false;
            switch (cmd) {
                case 'M':
                    if (first) {
                        const dvec2 p = base + pair();
                        open_ = false;
                        start_ = cur_ = p;
                        track(p);
                        open();
                        break;
                    }
                    [[fallthrough]];  // later pairs are line-tos
                case 'L': {
                    const dvec2 p = base + pair();
                    segment(1, &p);
                    break;
                }
                case 'H': {
                    const dvec2 p(rel ? cur_.x + number() : number(), cur_.y);
                    segment(1, &p);
                    break;
                }
                case 'V': {
                    const dvec2 p(cur_.x, rel ? cur_.y + number() : number());
                    segment(1, &p);
                    break;
                }
                case 'C':
                case 'S':
                    bezierTo(3, cmd == 'S', cubicBefore, base, lastCubic);
                    cubicNow = true;
                    break;
                case 'Q':
                case 'T':
                    bezierTo(2, cmd == 'T', quadBefore, base, lastQuad);
                    quadNow = true;
                    break;
                case 'A': {
                    Arc a;
                    a.rx = std::fabs(number());
                    skipCommaWsp();
                    a.ry = std::fabs(number());
                    skipCommaWsp();
                    a.phi = number();
                    skipCommaWsp();
                    a.large = flag();
                    skipCommaWsp();
                    a.sweep = flag();
                    skipCommaWsp();
                    a.from = cur_;
                    a.to = base + pair();
                    if (a.to == a.from) break;  // omitted (SVG: identical end points)
                    if (a.rx == 0.0 || a.ry == 0.0) {
                        segment(1, &a.to);
                        break;
                    }
                    SvgSubpath& sp = open();
                    a.subpath = out_.size() - 1;
                    a.segment = sp.degrees.size();
                    sp.degrees.push_back(0);  // placeholder: its one point is the end
                    sp.points.push_back(a.to);
                    track(a.to);
                    cur_ = a.to;
                    arcs.push_back(a);
                    break;
                }
            }
            cubicBefore = cubicNow;
            quadBefore = quadNow;
            first = false;
        } while (moreArguments());
    }
    lo = lo_;
    hi = hi_;
    return std::move(out_);
}

// Unit-circle cubic error bound for a piece of angle delta (see the top of the file).
double arcPieceError(double delta) {
    const double s = std::sin(0.25 * delta), c = std::cos(0.25 * delta);
    return (4.0 / 27.0) * s * s * s * s * s * s / (c * c);
}

// Appends the cubics of arc a (all but its start point) to points / degrees.
void arcToCubics(const Arc& a, double tolerance, std::vector<dvec2>& points, std::vector<unsigned char>& degrees) {
    const double phi = a.phi * (kPi / 180.0), cphi = std::cos(phi), sphi = std::sin(phi);
    const dvec2 h = 0.5 * (a.from - a.to);
    const double x1 = cphi * h.x + sphi * h.y, y1 = -sphi * h.x + cphi * h.y;
    double rx = a.rx, ry = a.ry;
    const double lambda = (x1 * x1) / (rx * rx) + (y1 * y1) / (ry * ry);
    if (lambda > 1.0) {
        const double r = std::sqrt(lambda);
        rx *= r;
        ry *= r;
    }
    const double num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1;
    const double den = rx * rx * y1 * y1 + ry * ry * x1 * x1;
    double coef = den > 0.0 ? std::sqrt(std::max(0.0, num / den)) : 0.0;
    if (a.large == a.sweep) coef = -coef;
    const double cxp = coef * rx * y1 / ry, cyp = -coef * ry * x1 / rx;
    const dvec2 mid = 0.5 * (a.from + a.to);
    const dvec2 centre(cphi * cxp - sphi * cyp + mid.x, sphi * cxp + cphi * cyp + mid.y);
    const double ux = (x1 - cxp) / rx, uy = (y1 - cyp) / ry, vx = (-x1 - cxp) / rx, vy = (-y1 - cyp) / ry;
    const double theta = std::atan2(uy, ux);
    double sweep = std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
    if (!a.sweep && sweep > 0.0) sweep -= 2.0 * kPi;
    if (a.sweep && sweep < 0.0) sweep += 2.0 * kPi;
    const double R = std::max(rx, ry);
    int n = std::max(1, static_cast<int>(std::ceil(std::fabs(sweep) / (0.5 * kPi))));
    while (n < kMaxArcPieces && R * arcPieceError(std::fabs(sweep) / n) > tolerance) n = std::min(kMaxArcPieces, n + std::max(1, n / 8));
    const double delta = sweep / n, k = (4.0 / 3.0) * std::tan(0.25 * delta);
    auto map = [&](double ex, double ey) {  // unit circle -> the ellipse
        return dvec2(centre.x + rx * cphi * ex - ry * sphi * ey, centre.y + rx * sphi * ex + ry * cphi * ey);
    };
    double c0 = std::cos(theta), s0 = std::sin(theta);
    for (int j = 1; j <= n; ++j) {
        const double b = theta + delta * j, c1 = std::cos(b), s1 = std::sin(b);
        points.push_back(map(c0 - k * s0, s0 + k * c0));
        points.push_back(map(c1 + k * s1, s1 - k * c1));
        points.push_back(j == n ? a.to : map(c1, s1));
        degrees.push_back(3);
        c0 = c1;
        s0 = s1;
    }
}

void checkOptions(const SvgPathOptions& o, const char* fn) {
    if (!(o.arcTolerance >= 1e-15 && o.arcTolerance <= 1.0))
        fail(fn, ": arcTolerance must be in [1e-15, 1] (got ", o.arcTolerance, ")");
}

}  // namespace

namespace {

std::vector<SvgSubpath> parse(const std::string& d, const SvgPathOptions& options, const char* fn) {
    checkOptions(options, fn);
    if (d.size() > kMaxLength) fail(fn, ": d is longer than 2^28 characters (got ", d.size(), ")");
    std::vector<Arc> arcs;
    dvec2 lo, hi;
    std::vector<SvgSubpath> out = Parser(d, fn).run(arcs, lo, hi);
    if (arcs.empty()) return out;
    const double size = std::max(hi.x - lo.x, hi.y - lo.y);
    const double tolerance = options.arcTolerance * size;
    std::size_t next = 0;
    for (std::size_t si = 0; si < out.size() && next < arcs.size(); ++si) {
        if (arcs[next].subpath != si) continue;
        SvgSubpath& sp = out[si];
        std::vector<dvec2> points{sp.points[0]};
        std::vector<unsigned char> degrees;
        std::size_t p = 1;
        for (std::size_t g = 0; g < sp.degrees.size(); ++g) {
            if (sp.degrees[g] == 0) {
                arcToCubics(arcs[next++], tolerance, points, degrees);
                ++p;
                continue;
            }
            for (int k = 0; k < sp.degrees[g]; ++k) points.push_back(sp.points[p++]);
            degrees.push_back(sp.degrees[g]);
        }
        sp.points = std::move(points);
        sp.degrees = std::move(degrees);
    }
    return out;
}

}  // namespace

std::vector<SvgSubpath> parseSvgPath(const std::string& d, const SvgPathOptions& options) {
    return parse(d, options, "parseSvgPath");
}

std::vector<SvgSubpath> detail::parseSvgPathAs(const std::string& d, const SvgPathOptions& options, const char* fn) {
    return parse(d, options, fn);
}

}  // namespace inbetween
