// SPDX-License-Identifier: MIT
// Every kernel that splits its items across the pool (inbetween/parallel.hpp): the same bytes
// for 1, 2, 3 and 8 threads on inputs large enough to split, each also checked against a closed
// form or a second computation (so a wrong split fails for the right reason), and a bad item in
// the second half throws the message the 1-thread call throws.
#include "helpers.hpp"

#include <glm/gtc/quaternion.hpp>

#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "inbetween/deform.hpp"
#include "inbetween/easing.hpp"
#include "inbetween/ffd.hpp"
#include "inbetween/morph.hpp"
#include "inbetween/parallel.hpp"
#include "inbetween/quaternion.hpp"
#include "../../core/src/parallel.hpp"

using namespace inbetween;
using th::dvec2;
using th::dvec3;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

struct ThreadCountGuard {
    ~ThreadCountGuard() { set_thread_count(1); }
};

// set_thread_count(n), then waits (at most 5 s) until its n - 1 workers have started, so the
// next call really splits.
void useThreads(unsigned n) {
    set_thread_count(n);
    for (int i = 0; i < 5000 && detail::parallelReadyWorkers() < n - 1; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    REQUIRE(detail::parallelReadyWorkers() == n - 1);
}

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// run() with 1 thread, then with 2, 3 and 8: the same bytes every time. Returns the 1-thread result.
template <class Run>
auto sameForEveryThreadCount(Run run) {
    ThreadCountGuard guard;
    set_thread_count(1);
    const auto one = run();
    for (unsigned n : {2u, 3u, 8u}) {
        useThreads(n);
        const auto many = run();
        INFO(n << " threads");
        CHECK(sameBytes(one, many));
    }
    return one;
}

// The message run() throws, or "" if it does not.
std::string errorOf(const std::function<void()>& run) {
    try {
        run();
    } catch (const InvalidArgument& e) {
        return e.what();
    }
    return "";
}

// The same InvalidArgument message for 1, 2, 3 and 8 threads; returns it.
std::string sameErrorForEveryThreadCount(const std::function<void()>& run) {
    ThreadCountGuard guard;
    set_thread_count(1);
    const std::string one = errorOf(run);
    REQUIRE(!one.empty());
    for (unsigned n : {2u, 3u, 8u}) {
        useThreads(n);
        INFO(n << " threads");
        CHECK(errorOf(run) == one);
    }
    return one;
}

// n points spread over the unit cube (a fixed low-discrepancy walk), interleaved x y z.
std::vector<double> cubePoints(std::size_t n) {
    std::vector<double> v(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
        v[3 * i] = std::fmod(0.1 + i * 0.6180339887498949, 1.0);
        v[3 * i + 1] = std::fmod(0.2 + i * 0.7548776662466927, 1.0);
        v[3 * i + 2] = std::fmod(0.3 + i * 0.5698402909980532, 1.0);
    }
    return v;
}

std::vector<dvec3> asPoints(const std::vector<double>& flat) {
    std::vector<dvec3> p(flat.size() / 3);
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = dvec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
    return p;
}

template <class V>
std::vector<double> flatten(const std::vector<V>& pts) {
    std::vector<double> out;
    for (const V& p : pts)
        for (int k = 0; k < V::length(); ++k) out.push_back(p[k]);
    return out;
}

// An affine map: FFD, grid and other deformers of degree >= 1 reproduce it exactly (linear
// precision), which gives every split point a closed-form image.
dvec3 affine(const dvec3& p) {
    return dvec3(1.5 * p.x + 0.25 * p.y - 0.1 * p.z + 0.3, -0.2 * p.x + 0.9 * p.y + 0.4 * p.z - 1.0,
                 0.1 * p.x - 0.3 * p.y + 1.2 * p.z + 2.0);
}

Image testImage(int w, int h, int seed) {
    Image im{w, h, std::vector<std::uint8_t>(4u * w * h)};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 4; ++c)
                im.data[4u * (static_cast<std::size_t>(y) * w + x) + c] =
                    static_cast<std::uint8_t>((x * (3 + c) + y * (5 + seed) + 40 * c + 17 * seed) % 256);
    return im;
}

}  // namespace

TEST_CASE("Lattice::deform: the same bytes for every thread count, and an affine lattice maps affinely, errors as with 1 thread",
          "[parallel]") {
    for (int degree : {3, 2, 4}) {  // the power kernels (3, 2) and the general one (4)
        LatticeOptions o;
        o.divisions = {4, 4, 4};
        o.degree = {degree, degree, degree};
        o.outside = OutsidePoints::Extrapolate;
        Lattice lattice(o);
        std::vector<dvec3> moved = lattice.restPoints();
        for (dvec3& p : moved) p = affine(p);
        lattice.setControlPoints(moved);
        const std::vector<double> in = cubePoints(20001);
        const auto out = sameForEveryThreadCount([&] {
            std::vector<double> r(in.size());
            lattice.deform(in.data(), r.data(), in.size() / 3);
            return r;
        });
        INFO("degree " << degree);
        double worst = 0.0;
        for (std::size_t i = 0; i < in.size() / 3; ++i) {
            const dvec3 want = affine(dvec3(in[3 * i], in[3 * i + 1], in[3 * i + 2]));
            worst = std::max(worst, th::dist(dvec3(out[3 * i], out[3 * i + 1], out[3 * i + 2]), want));
        }
        CHECK(worst < 1e-12);
    }
    {  // a bad point in the second half throws the 1-thread message
        LatticeOptions o;
        Lattice lattice(o);
        std::vector<double> in = cubePoints(60000);
        in[3 * 45000 + 1] = kNaN;
        in[3 * 52000] = kNaN;
        std::vector<double> out(in.size());
        const std::string e = sameErrorForEveryThreadCount([&] { lattice.deform(in.data(), out.data(), 60000); });
        CHECK(e.rfind("Lattice.deform: vertices[45000] must be finite", 0) == 0);
    }
}

TEST_CASE("Curve::points: the same bytes for every thread count, and Curve::point's values, errors as with 1 thread", "[parallel]") {
    const std::vector<dvec2> keys{{0, 0}, {1, 2}, {3, 1}, {4, 4}, {6, 0}, {7, 3}};
    // The unit-breakpoint cubic kernel (2D and 3D) and the general path (Bezier basis).
    const Curve curves[] = {catmullRom(keys), catmullRom({dvec3(0, 0, 1), dvec3(1, 2, 0), dvec3(3, 1, 2), dvec3(4, 4, 1)}),
                            bezier({dvec2(0, 0), dvec2(1, 2), dvec2(3, 1), dvec2(4, 4), dvec2(5, 0), dvec2(6, 1), dvec2(7, 3)})};
    for (const Curve& c : curves) {
        const double lo = c.uMin(), hi = c.uMax();
        std::vector<double> us(40001);
        for (std::size_t i = 0; i < us.size(); ++i) us[i] = lo + (hi - lo) * std::fmod(i * 0.6180339887498949, 1.0);
        const int dim = c.dim();
        const auto out = sameForEveryThreadCount([&] {
            std::vector<double> r(us.size() * dim);
            c.points(us.data(), us.size(), r.data());
            return r;
        });
        double worst = 0.0;
        for (std::size_t i = 0; i < us.size(); i += 7) {
            const dvec3 p = c.point(us[i]);
            for (int k = 0; k < dim; ++k) worst = std::max(worst, std::fabs(out[i * dim + k] - p[k]));
        }
        CHECK(worst < 1e-12);
    }
    {  // a u outside the domain in the second half throws the 1-thread message
        const std::vector<dvec2> keys{{0, 0}, {1, 2}, {3, 1}, {4, 4}};
        for (const Curve& c : {catmullRom(keys), bezier({dvec2(0, 0), dvec2(1, 2), dvec2(3, 1), dvec2(4, 4)})}) {
            std::vector<double> us(50000, 0.5 * c.uMax());
            us[33333] = 99.0;
            us[47000] = kNaN;
            std::vector<double> out(us.size() * 2);
            const std::string e = sameErrorForEveryThreadCount([&] { c.points(us.data(), us.size(), out.data()); });
            CHECK(e.find("us[33333]") != std::string::npos);
        }
    }
}

TEST_CASE("DistanceTime::sample: the same bytes for every thread count and the closed form, errors as with 1 thread", "[parallel]") {
    std::vector<double> ts(30001);
    for (std::size_t i = 0; i < ts.size(); ++i) ts[i] = std::fmod(i * 0.6180339887498949, 1.0);
    const Ease sine = easeSine();
    const auto s = sameForEveryThreadCount([&] {
        std::vector<double> r(ts.size());
        sine->sample(ts.data(), ts.size(), r.data());
        return r;
    });
    double worst = 0.0;
    for (std::size_t i = 0; i < ts.size(); ++i)
        worst = std::max(worst, std::fabs(s[i] - 0.5 * (1.0 - std::cos(3.141592653589793 * ts[i]))));  // EQ 44
    CHECK(worst < 1e-15);
    // A family with its own batch kernel: sample agrees with at().
    const Ease css = cubicBezierEase(0.25, 0.1, 0.25, 1.0);
    const auto c = sameForEveryThreadCount([&] {
        std::vector<double> r(ts.size());
        css->sample(ts.data(), ts.size(), r.data());
        return r;
    });
    worst = 0.0;
    for (std::size_t i = 0; i < ts.size(); i += 5) worst = std::max(worst, std::fabs(c[i] - css->at(ts[i])));
    CHECK(worst < 1e-12);
    {  // a bad t in the second half throws the 1-thread message
        std::vector<double> ts(40000, 0.25);
        ts[31000] = 1.5;
        ts[39000] = kNaN;
        std::vector<double> out(ts.size());
        const Ease e = easeSine();
        const std::string msg = sameErrorForEveryThreadCount([&] { e->sample(ts.data(), ts.size(), out.data()); });
        CHECK(msg.find("ts[31000]") != std::string::npos);
    }
}

TEST_CASE("slerpBatch: the same bytes for every thread count and rotations by u theta, errors as with 1 thread", "[parallel]") {
    const std::size_t n = 30001;
    std::vector<double> q1(4 * n), q2(4 * n), us(n);
    for (std::size_t i = 0; i < n; ++i) {
        // q1 = identity, q2 = a turn by theta about z: slerp is the turn by u theta.
        const double theta = 3.0 * std::fmod(i * 0.7548776662466927, 1.0);
        q1[4 * i + 3] = 1.0;
        q2[4 * i + 2] = std::sin(theta / 2);
        q2[4 * i + 3] = std::cos(theta / 2);
        us[i] = std::fmod(i * 0.6180339887498949, 1.0);
    }
    const auto out = sameForEveryThreadCount([&] {
        std::vector<double> r(4 * n);
        slerpBatch(q1.data(), q2.data(), us.data(), n, r.data());
        return r;
    });
    double worst = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double half = 0.5 * us[i] * 2.0 * std::atan2(q2[4 * i + 2], q2[4 * i + 3]);
        worst = std::max({worst, std::fabs(out[4 * i]), std::fabs(out[4 * i + 1]),
                          std::fabs(out[4 * i + 2] - std::sin(half)), std::fabs(out[4 * i + 3] - std::cos(half))});
    }
    CHECK(worst < 1e-14);
    {  // a bad quaternion in the second half (odd index) throws the 1-thread message
        const std::size_t n = 40000;
        std::vector<double> q1(4 * n, 0.0), q2(4 * n, 0.0), us(n, 0.5), out(4 * n);
        for (std::size_t i = 0; i < n; ++i) q1[4 * i + 3] = q2[4 * i] = 1.0;
        q2[4 * 30001 + 1] = 0.5;  // norm 1.118
        us[35000] = kNaN;
        const std::string e = sameErrorForEveryThreadCount([&] { slerpBatch(q1.data(), q2.data(), us.data(), n, out.data()); });
        CHECK(e.rfind("slerpBatch: q2s[30001] must be a unit quaternion", 0) == 0);
    }
}

TEST_CASE("QuaternionCurve::sample: the same bytes for every thread count and QuaternionCurve::at, errors as with 1 thread", "[parallel]") {
    const std::vector<Quat> keys{Quat(1, 0, 0, 0), fromAxisAngle(dvec3(0, 0, 1), 1.0), fromAxisAngle(dvec3(1, 1, 0), 2.0),
                                 fromAxisAngle(dvec3(0, 1, 0), -1.0)};
    for (QuaternionMethod m : {QuaternionMethod::Bezier, QuaternionMethod::Squad, QuaternionMethod::CatmullRom}) {
        QuaternionCurveOptions o;
        o.method = m;
        const QuaternionCurve curve(keys, o);
        std::vector<double> us(20001);
        for (std::size_t i = 0; i < us.size(); ++i) us[i] = 3.0 * std::fmod(i * 0.6180339887498949, 1.0);
        us[100] = 2.0;  // a key: exactly keys[2]
        const auto out = sameForEveryThreadCount([&] {
            std::vector<double> r(4 * us.size());
            curve.sample(us.data(), us.size(), r.data());
            return r;
        });
        CHECK(out[400] == keys[2].x);
        CHECK(out[403] == keys[2].w);
        double worstNorm = 0.0;
        for (std::size_t i = 0; i < us.size(); ++i)
            worstNorm = std::max(worstNorm, std::fabs(std::hypot(std::hypot(out[4 * i], out[4 * i + 1]),
                                                                 std::hypot(out[4 * i + 2], out[4 * i + 3])) - 1.0));
        CHECK(worstNorm < 1e-12);
    }
    {  // a bad u in the second half throws the 1-thread message
        const QuaternionCurve curve({Quat(1, 0, 0, 0), fromAxisAngle(dvec3(0, 0, 1), 1.0)});
        std::vector<double> us(30000, 0.5), out(4 * us.size());
        us[20000] = 7.0;
        us[25000] = -3.0;
        const std::string e = sameErrorForEveryThreadCount([&] { curve.sample(us.data(), us.size(), out.data()); });
        CHECK(e.find("(got 7)") != std::string::npos);
    }
}

TEST_CASE("GridDeformer: deform and deformed the same bytes for every thread count, and an affine grid maps affinely",
          "[parallel]") {
    GridDeformer grid(dvec2(0, 0), dvec2(1, 1), 8, 6, GridOutside::Extrapolate);
    for (int j = 0; j <= 6; ++j)
        for (int i = 0; i <= 8; ++i) {
            const dvec3 a = affine(dvec3(grid.restVertex(i, j), 0.0));
            grid.setVertex(i, j, dvec2(a.x, a.y));
        }
    std::vector<dvec2> pts(30001);
    for (std::size_t i = 0; i < pts.size(); ++i)
        pts[i] = dvec2(1.2 * std::fmod(i * 0.6180339887498949, 1.0) - 0.1, std::fmod(i * 0.7548776662466927, 1.0));
    const auto out = sameForEveryThreadCount([&] { return flatten(grid.deform(pts)); });
    double worst = 0.0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const dvec3 a = affine(dvec3(pts[i], 0.0));
        worst = std::max(worst, std::hypot(out[2 * i] - a.x, out[2 * i + 1] - a.y));
    }
    CHECK(worst < 1e-12);
    grid.embed(pts);
    const auto embedded = sameForEveryThreadCount([&] { return flatten(grid.deformed()); });
    CHECK(sameBytes(embedded, out));
}

TEST_CASE("PolylineDeformer: deform the same bytes for every thread count, and a translated polyline translates",
          "[parallel]") {
    std::vector<dvec2> line;
    for (int i = 0; i <= 40; ++i) line.push_back(dvec2(0.25 * i, std::sin(0.3 * i)));
    const PolylineDeformer deformer(line);
    std::vector<dvec2> moved = line;
    for (dvec2& p : moved) p += dvec2(0.75, -2.0);
    std::vector<dvec2> pts(12001);
    for (std::size_t i = 0; i < pts.size(); ++i)
        pts[i] = dvec2(10.0 * std::fmod(i * 0.6180339887498949, 1.0), 0.8 * std::fmod(i * 0.7548776662466927, 1.0) - 0.4);
    const auto out = sameForEveryThreadCount([&] { return flatten(deformer.deform(pts, moved)); });
    double worst = 0.0;
    for (std::size_t i = 0; i < pts.size(); ++i)
        worst = std::max(worst, std::hypot(out[2 * i] - (pts[i].x + 0.75), out[2 * i + 1] - (pts[i].y - 2.0)));
    CHECK(worst < 1e-9);
    // A bad coordinate in the second half of a remap: the 1-thread message.
    std::vector<PolylineCoord> coords = deformer.locate(pts);
    coords[9000].along = kNaN;
    coords[11000].segment = 99;
    const std::string e = sameErrorForEveryThreadCount([&] { deformer.remap(coords, moved); });
    CHECK(e.find("coords[9000]") != std::string::npos);
}

TEST_CASE("taper, twist, bend and deformChain: the same bytes for every thread count and their closed forms",
          "[parallel]") {
    const std::vector<dvec3> v = asPoints(cubePoints(20001));
    Taper taperOp;  // default: f(a) = 1 - a along z, linear
    const auto tp = sameForEveryThreadCount([&] { return flatten(taper(v, taperOp)); });
    Twist twistOp;
    twistOp.rate = 1.3;
    const auto tw = sameForEveryThreadCount([&] { return flatten(twist(v, twistOp)); });
    Bend bendOp;
    bendOp.rate = 0.7;
    const auto bd = sameForEveryThreadCount([&] { return flatten(bend(v, bendOp)); });
    Twist half;
    half.rate = 0.65;
    const GlobalDeformation chain({half, half});
    const auto ch = sameForEveryThreadCount([&] { return flatten(chain.apply(v)); });
    double worst = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const dvec3 p = v[i];
        const double f = std::clamp(1.0 - p.z, 0.0, 1.0);  // held past the end keys
        const dvec3 wantTaper(f * p.x, f * p.y, p.z);
        const double th = 1.3 * p.z, c = std::cos(th), s = std::sin(th);
        const dvec3 wantTwist(c * p.x - s * p.y, s * p.x + c * p.y, p.z);
        // The bend about y towards z, centre 0, no region limits (deform.hpp).
        const double k = 0.7, b = k * p.y;
        const dvec3 wantBend(p.x, -std::sin(b) * (p.z - 1 / k), std::cos(b) * (p.z - 1 / k) + 1 / k);
        for (int a = 0; a < 3; ++a) {
            worst = std::max(worst, std::fabs(tp[3 * i + a] - wantTaper[a]));
            worst = std::max(worst, std::fabs(tw[3 * i + a] - wantTwist[a]));
            worst = std::max(worst, std::fabs(bd[3 * i + a] - wantBend[a]));
            worst = std::max(worst, std::fabs(ch[3 * i + a] - wantTwist[a]));  // two half twists
        }
    }
    CHECK(worst < 1e-12);
}

TEST_CASE("crossDissolve: the same bytes for every thread count and round((1 - t) a + t b)", "[parallel]") {
    const Image a = testImage(300, 200, 1), b = testImage(300, 200, 2);
    const auto out = sameForEveryThreadCount([&] { return crossDissolve(a, b, 0.3).data; });
    bool exact = true;
    for (std::size_t i = 0; i < out.size(); ++i)
        exact &= out[i] == static_cast<std::uint8_t>(std::floor(0.7f * a.data[i] + 0.3f * b.data[i] + 0.5f));
    CHECK(exact);
}

TEST_CASE("FeatureMorph: frames, warps and rows the same bytes for every thread count, and identical lines dissolve",
          "[parallel]") {
    const Image a = testImage(256, 192, 3), b = testImage(256, 192, 4);
    const std::vector<LinePair> lines{{{30, 40}, {200, 60}, {50, 20}, {180, 90}},
                                      {{60, 150}, {90, 30}, {40, 160}, {120, 40}},
                                      {{220, 170}, {130, 120}, {210, 150}, {140, 100}}};
    for (double pb : {2.0, 1.3}) {  // b = 2 and a general b: two of the kernel's variants
        FeatureMorphOptions o;
        o.b = pb;
        FeatureMorph morph(a, b, lines, o);
        const auto frame = sameForEveryThreadCount([&] { return morph.frame(0.4).data; });
        const auto warpA = sameForEveryThreadCount([&] { return morph.warpA(0.4).data; });
        const auto all = sameForEveryThreadCount([&] {
            std::vector<std::uint8_t> f(frame.size()), wa(frame.size()), wb(frame.size());
            morph.frameAndWarps(0.4, f.data(), wa.data(), wb.data());
            f.insert(f.end(), wa.begin(), wa.end());
            f.insert(f.end(), wb.begin(), wb.end());
            return f;
        });
        // frameAndWarps gives frame's and warpA's bytes (the same taps).
        CHECK(std::memcmp(all.data(), frame.data(), frame.size()) == 0);
        CHECK(std::memcmp(all.data() + frame.size(), warpA.data(), frame.size()) == 0);
        // Rows 50..170 alone: the frame's rows.
        const auto rows = sameForEveryThreadCount([&] {
            std::vector<std::uint8_t> r(4u * 256 * 120);
            morph.frameRows(0.4, 50, 170, r.data());
            return r;
        });
        CHECK(std::memcmp(rows.data(), frame.data() + 4u * 256 * 50, rows.size()) == 0);
    }
    // The same line in A and B: the warps are the identity, and the frame is the cross-dissolve
    // (within one level: the warped positions are float sums).
    std::vector<LinePair> same = lines;
    for (LinePair& l : same) {
        l.b1 = l.a1;
        l.b2 = l.a2;
    }
    FeatureMorph identity(a, b, same);
    const auto frame = sameForEveryThreadCount([&] { return identity.frame(0.5).data; });
    const Image dissolve = crossDissolve(a, b, 0.5);
    int worst = 0;
    for (std::size_t i = 0; i < frame.size(); ++i) worst = std::max(worst, std::abs(frame[i] - dissolve.data[i]));
    CHECK(worst <= 1);
}

TEST_CASE("SequenceMorph::frame: the same bytes for every thread count, and the frame's FeatureMorph", "[parallel]") {
    std::vector<Image> fa, fb;
    for (int i = 0; i < 3; ++i) {
        fa.push_back(testImage(200, 160, i));
        fb.push_back(testImage(200, 160, 5 + i));
    }
    const std::vector<LineKey> keys{{0.0, {{{20, 30}, {150, 40}, {30, 20}, {140, 70}}}},
                                    {2.0, {{{40, 120}, {170, 100}, {20, 140}, {160, 90}}}}};
    SequenceMorph seq(fa, fb, keys);
    const auto out = sameForEveryThreadCount([&] { return seq.frame(1, 0.3).data; });
    FeatureMorph alone(fa[1], fb[1], linesAtFrame(keys, 1.0));
    CHECK(sameBytes(out, alone.frame(0.3).data));
}
