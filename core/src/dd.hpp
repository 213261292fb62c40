// SPDX-License-Identifier: MIT
// Internal: double-double arithmetic, a value as an unevaluated sum hi + lo of two doubles
// (about 106 bits). Error-free transformations: twoSum (Knuth), twoProd (Dekker's split
// with 2^27 + 1, no FMA needed, so native and WASM builds agree bit for bit).
#pragma once

namespace inbetween {
namespace dd {

struct DD {
    double hi, lo;
};

// a + b exactly, as s + e.
inline DD twoSum(double a, double b) {
    const double s = a + b, bb = s - a;
    return {s, (a - (s - bb)) + (b - bb)};
}

// a * b exactly, as p + e.
inline DD twoProd(double a, double b) {
    const double p = a * b;
    const double ca = 134217729.0 * a, ah = ca - (ca - a), al = a - ah;
    const double cb = 134217729.0 * b, bh = cb - (cb - b), bl = b - bh;
    return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
}

inline DD add(DD p, DD q) {
    DD s = twoSum(p.hi, q.hi);
    s.lo += p.lo + q.lo;
    return twoSum(s.hi, s.lo);
}

inline DD mul(DD p, double v) {
    DD r = twoProd(p.hi, v);
    r.lo += p.lo * v;
    return twoSum(r.hi, r.lo);
}

}  // namespace dd
}  // namespace inbetween
