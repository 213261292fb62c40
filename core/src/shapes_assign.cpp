// SPDX-License-Identifier: MIT
// The assignment problem (pairing the rings of two key shapes): the Hungarian method in its
// shortest-augmenting-path form with row and column potentials (Kuhn 1955, Munkres 1957;
// the O(n^2 m) organisation of Jonker and Volgenant 1987). Row i is added by growing a
// shortest path in the reduced costs c(i, j) - u_i - v_j >= 0 until it reaches a free column,
// then the path's assignments are flipped.
#include "inbetween/shape_rings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "check.hpp"

namespace inbetween {

std::vector<int> assignRows(const std::vector<double>& cost, std::size_t n, std::size_t m) {
    constexpr const char* fn = "assignRows";
    using detail::fail;
    if (n > m) fail(fn, ": n must be <= m (got n = ", n, ", m = ", m, ")");
    if (m > kMaxRingsPerKey) fail(fn, ": m must be <= ", kMaxRingsPerKey, " (got ", m, ")");
    if (cost.size() != n * m) fail(fn, ": cost must hold n * m = ", n * m, " values (got ", cost.size(), ")");
    for (std::size_t i = 0; i < cost.size(); ++i)
        if (!std::isfinite(cost[i])) fail(fn, ": cost[", i, "] must be finite (got ", cost[i], ")");
    const double inf = std::numeric_limits<double>::infinity();
    // 1-based: column 0 is the virtual start of each search, row 0 "none".
    std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0), minv(m + 1);
    std::vector<std::size_t> owner(m + 1, 0), way(m + 1, 0);
    std::vector<char> used(m + 1);
    for (std::size_t i = 1; i <= n; ++i) {
        owner[0] = i;
        std::size_t j0 = 0;
        std::fill(minv.begin(), minv.end(), inf);
        std::fill(used.begin(), used.end(), 0);
        do {
            used[j0] = 1;
            const std::size_t i0 = owner[j0];
            double delta = inf;
            std::size_t j1 = 0;
            for (std::size_t j = 1; j <= m; ++j) {
                if (used[j]) continue;
                const double reduced = cost[(i0 - 1) * m + (j - 1)] - u[i0] - v[j];
                if (reduced < minv[j]) {
                    minv[j] = reduced;
                    way[j] = j0;
                }
                if (minv[j] < delta) {
                    delta = minv[j];
                    j1 = j;
                }
            }
            for (std::size_t j = 0; j <= m; ++j) {
                if (used[j]) {
                    u[owner[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
        } while (owner[j0] != 0);
        do {  // flip the augmenting path
            const std::size_t j1 = way[j0];
            owner[j0] = owner[j1];
            j0 = j1;
        } while (j0 != 0);
    }
    std::vector<int> column(n, -1);
    for (std::size_t j = 1; j <= m; ++j)
        if (owner[j] != 0) column[owner[j] - 1] = static_cast<int>(j - 1);
    return column;
}

}  // namespace inbetween
