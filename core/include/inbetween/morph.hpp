// SPDX-License-Identifier: MIT
// inbetween/morph.hpp: 2D image morphing (Figs. 104-113, EQ 73): mesh warping with a
// two-pass resampling, feature-line warping (Beier and Neely 1992), cross-dissolve, and
// morphs of animated sequences (Fig. 109).
//
// Conventions
// - Images are RGBA8, row-major, top row first, 4 bytes per pixel, straight (not
//   premultiplied) alpha. Arithmetic is in float; results are rounded half up and clamped to
//   [0, 255]. Pixel (i, j) has its centre at the point (i, j) (x right, y down), as in
//   Fig. 113; pixel i covers [i - 0.5, i + 0.5].
// - The two images of a morph must have the same width and height (> 0); the result has that
//   size. Different sizes throw: scale one to the other first.
// - t runs over [0, 1]: t = 0 is image A (warped by the identity), t = 1 is image B.
// - Cross-dissolve (Fig. 105, and Fig. 109's C = alpha C1 + (1 - alpha) C2 with alpha = 1 - t):
//   out = round((1 - t) * a + t * b) per channel.
// - Feature lines (Figs. 110-113, EQ 73): each LinePair is a directed segment in A and its
//   counterpart in B. Frame t interpolates every pair to an intermediate line (endpoints
//   linearly, or centre, angle and length: the latter keeps a turning line from shrinking),
//   warps A and B to those lines and dissolves. For a pixel P and intermediate line P1 -> P2
//   (V = P2 - P1, W = P - P1): v = W.V / |V|^2 along the line (Fig. 110; the printed
//   `dot(W,V)/Lv*Lv` misses its parentheses) and the perpendicular coordinate is the signed
//   cross(W, V) / |V| (the printed sqrt(Lw^2 - Lv^2) is neither signed nor a distance). In the
//   source image, with T = Q2 - Q1 and S = (T.y, -T.x) (Fig. 111): Q = Q1 + v T + u S / |T|
//   (LineMode::Absolute, Beier and Neely's pixels off the line), or with u = cross / |V|^2 and
//   Q = Q1 + v T + u S (LineMode::Relative: Fig. 110's length-relative coordinate, so the
//   offset scales with the line). Weight (EQ 73): w = (|P2 - P1|^p / (a + dist))^b, dist the
//   distance from P to the segment (to the nearer endpoint beyond its ends), the length that
//   of the intermediate line, so one weight serves both warps. The displacement sums close
//   after the loop over lines (Fig. 113 closes them inside it); colour is sampled bilinearly,
//   clamped to the image (Fig. 113 rounds to the nearest pixel and can read outside it).
//   Defaults a = 1 (pixels), b = 2, p = 0.5 (Beier and Neely suggest a small a > 0, b in
//   [0.5, 2], p in [0, 1]). An intermediate line shorter than 1e-6 pixels (endpoint
//   interpolation of a line that turns half way round) is left out of that frame.
// - Mesh warping (Figs. 104-108): two grids of cols x rows control points (row-major, same
//   topology). Each grid row must have strictly increasing x and each grid column strictly
//   increasing y (no folds), so grid columns are curves x(y) and grid rows curves y(x). The
//   intermediate grid interpolates the points linearly. The warp is two 1D passes (Smythe
//   1990): the auxiliary grid takes x from the destination and y from the source (Fig. 106);
//   pass 1 resamples each row of the source into the auxiliary image (Fig. 107), pass 2 each
//   column of the auxiliary image into the destination (Fig. 108). Grid lines are monotone
//   piecewise-cubic Hermite splines (Fritsch-Carlson) through their points, and so is each
//   scanline's 1D map through its crossings. Each output pixel [i - 0.5, i + 0.5] maps to an
//   input range, over which the input (pixels as boxes) is averaged with fractional coverage
//   at the ends (Fig. 107's "3.1 to 5.5"); a range shorter than one pixel is widened to one
//   pixel about its centre, i.e. linear interpolation when magnifying. Beyond the first and
//   last grid lines the 1D maps continue with slope 1 (grid lines: slope 0), so a grid
//   should span the image (regularGrid does); crossings that would fold are dropped.
// - Sequences (Fig. 109): frame i of sequence A morphs with frame i of sequence B; the line
//   pairs are key-framed over the frame index and interpolated linearly between keys
//   (held before the first and after the last key; where lerped endpoints would meet, the
//   nearer key's line is used); by default t = i / (frames - 1).
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "inbetween/errors.hpp"

namespace inbetween {

// An RGBA8 image (see the conventions above). data.size() == 4 * width * height.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> data;
};

// Throws unless width, height > 0 and data holds 4 * width * height bytes.
void checkImage(const Image& image, const char* fn, const char* arg);

// Bilinear sample at (x, y), the coordinates clamped to [0, width-1] x [0, height-1]; the
// four channels as floats in [0, 255].
glm::vec4 sampleBilinear(const Image& image, double x, double y);

// round((1 - t) a + t b) per channel; a and b the same size, t finite.
Image crossDissolve(const Image& a, const Image& b, double t);

// ---- feature lines -------------------------------------------------------------------------

struct Segment {
    glm::dvec2 p1, p2;
};

// A feature line in image A (a1 -> a2) and the same feature in image B (b1 -> b2).
struct LinePair {
    glm::dvec2 a1, a2, b1, b2;
};

enum class LineMode { Absolute, Relative };
enum class LineInterpolation { Endpoints, CenterAngleLength };

struct FeatureMorphOptions {
    double a = 1.0;  // > 0: pixels near a line follow it more exactly as a -> 0
    double b = 2.0;  // >= 0: how fast a line's influence falls off with distance
    double p = 0.5;  // >= 0: how much longer lines weigh more (0: all alike)
    LineMode mode = LineMode::Absolute;
    LineInterpolation interpolation = LineInterpolation::Endpoints;
    bool simd = true;  // 4-lane kernels (WASM SIMD128 or SSE2) where compiled; false: scalar.
                       // Both give the same bytes.
};

// The intermediate lines at t: endpoints lerped, or centre lerped, angle along the shorter
// turn and length lerped (CenterAngleLength).
std::vector<Segment> interpolateLines(const std::vector<LinePair>& lines, double t,
                                      LineInterpolation interpolation = LineInterpolation::Endpoints);

// Warps `src` so that the lines `from` (in src) move to `to` (in the result): one
// Beier-Neely warp (Fig. 113 corrected). from and to have the same number (>= 1) of lines.
Image featureWarp(const Image& src, const std::vector<Segment>& from, const std::vector<Segment>& to,
                  const FeatureMorphOptions& options = {});

namespace detail {
struct FeatureKernel;
struct MeshKernel;
}  // namespace detail

// A feature-line morph between two images: holds float copies of both images and the
// buffers of its frames, so frame(t) allocates nothing after the first call.
class FeatureMorph {
public:
    FeatureMorph(const Image& a, const Image& b, std::vector<LinePair> lines,
                 const FeatureMorphOptions& options = {});
    FeatureMorph(FeatureMorph&&) noexcept;
    FeatureMorph& operator=(FeatureMorph&&) noexcept;
    ~FeatureMorph();

    int width() const;
    int height() const;
    const std::vector<LinePair>& lines() const;
    const FeatureMorphOptions& options() const;
    void setLines(std::vector<LinePair> lines);       // same checks as the constructor
    void setOptions(const FeatureMorphOptions& options);
    std::vector<Segment> linesAt(double t) const;      // the intermediate lines

    // Write 4 * width * height bytes to out (t finite; outside [0, 1] extrapolates).
    void frame(double t, std::uint8_t* out);
    void warpA(double t, std::uint8_t* out);  // A warped to the lines at t
    void warpB(double t, std::uint8_t* out);  // B warped to the lines at t
    // frame(t), warpA(t) and warpB(t) at the cost of one frame (the same bytes as the three
    // calls); each out holds 4 * width * height bytes.
    void frameAndWarps(double t, std::uint8_t* frame, std::uint8_t* warpA, std::uint8_t* warpB);
    // Rows [y0, y1) of frame(t) into out (4 * width * (y1 - y0) bytes): rows are independent,
    // so several workers (each with its own morph) can share a frame.
    void frameRows(double t, int y0, int y1, std::uint8_t* out);
    Image frame(double t);
    Image warpA(double t);
    Image warpB(double t);

private:
    std::unique_ptr<detail::FeatureKernel> k_;
};

// ---- mesh warping --------------------------------------------------------------------------

// cols x rows points, row-major: points[r * cols + c].
struct MeshGrid {
    int cols = 0;
    int rows = 0;
    std::vector<glm::dvec2> points;
};

// A regular grid from (0, 0) to (width - 1, height - 1): cols, rows >= 2.
MeshGrid regularGrid(int width, int height, int cols, int rows);

// Throws unless cols, rows >= 2, points.size() == cols * rows, every point finite, rows
// strictly increasing in x and columns strictly increasing in y.
void checkGrid(const MeshGrid& grid, const char* fn, const char* arg);

// (1 - t) a + t b point by point; a and b of the same topology.
MeshGrid interpolateGrid(const MeshGrid& a, const MeshGrid& b, double t);

// Warps src so that grid `from` (in src) moves to grid `to`: the two-pass warp.
Image meshWarp(const Image& src, const MeshGrid& from, const MeshGrid& to);

class MeshMorph {
public:
    // simd: the 4-lane kernels where compiled (default), or the scalar ones (same bytes).
    MeshMorph(const Image& a, const Image& b, MeshGrid gridA, MeshGrid gridB, bool simd = true);
    MeshMorph(MeshMorph&&) noexcept;
    MeshMorph& operator=(MeshMorph&&) noexcept;
    ~MeshMorph();

    int width() const;
    int height() const;
    const MeshGrid& gridA() const;
    const MeshGrid& gridB() const;
    void setGrids(MeshGrid gridA, MeshGrid gridB);
    MeshGrid gridAt(double t) const;

    void frame(double t, std::uint8_t* out);
    void warpA(double t, std::uint8_t* out);
    void warpB(double t, std::uint8_t* out);
    void frameAndWarps(double t, std::uint8_t* frame, std::uint8_t* warpA, std::uint8_t* warpB);
    Image frame(double t);
    Image warpA(double t);
    Image warpB(double t);

    // Columns [x0, x1) (0 <= x0 < x1 <= width) of frame(t) into out, 4 * (x1 - x0) * height
    // bytes (a (x1 - x0)-wide image): both passes for just those columns (a pixel of pass 1
    // reads one source row, a column of pass 2 one column of pass 1), so workers each holding
    // their own morph can share a frame. The same bytes as those columns of frame(t).
    void frameColumns(double t, int x0, int x1, std::uint8_t* out);

private:
    std::unique_ptr<detail::MeshKernel> k_;
};

// ---- animated sequences (Fig. 109) ---------------------------------------------------------

// The line pairs at one frame index (keys in increasing frame order, same count of pairs).
struct LineKey {
    double frame = 0.0;
    std::vector<LinePair> lines;
};

// Line pairs at frame index f: linear between the keys around f, held outside them.
std::vector<LinePair> linesAtFrame(const std::vector<LineKey>& keys, double f);

class SequenceMorph {
public:
    // framesA and framesB: the same number (>= 1) of images, all of one size.
    SequenceMorph(std::vector<Image> framesA, std::vector<Image> framesB, std::vector<LineKey> keys,
                  const FeatureMorphOptions& options = {});
    SequenceMorph(SequenceMorph&&) noexcept;
    SequenceMorph& operator=(SequenceMorph&&) noexcept;
    ~SequenceMorph();

    int frames() const;
    int width() const;
    int height() const;
    std::vector<LinePair> linesAt(int i) const;
    // Frame i (0 <= i < frames()) of A morphed with frame i of B at t (default i / (n - 1),
    // 0 for a single frame).
    void frame(int i, double t, std::uint8_t* out);
    // Rows [y0, y1) of frame(i, t) into out (4 * width * (y1 - y0) bytes): rows are
    // independent, as FeatureMorph::frameRows's.
    void frameRows(int i, double t, int y0, int y1, std::uint8_t* out);
    Image frame(int i);
    Image frame(int i, double t);

private:
    std::vector<Image> a_, b_;
    std::vector<LineKey> keys_;
    FeatureMorphOptions options_;
    FeatureMorph& morphAt(int i, double t, const char* fn);  // checks i and t
    std::unique_ptr<FeatureMorph> morph_;  // rebuilt per frame index (images change)
    int current_ = -1;
};

}  // namespace inbetween
