// SPDX-License-Identifier: MIT
// Uses the installed library the way a downstream project would: one umbrella header, one
// curve, and a check that the interpolating curve passes through its keys.
#include <inbetween/inbetween.hpp>

#include <glm/geometric.hpp>

#include <cstdio>
#include <vector>

int main() {
    const std::vector<glm::dvec2> keys{{0, 0}, {1, 2}, {3, 1}, {4, 4}};
    const inbetween::Curve curve = inbetween::catmullRom(keys);

    int failures = 0;
    for (int i = 0; i < static_cast<int>(keys.size()); ++i) {
        const glm::dvec3 p = curve.point(i);
        const double err = glm::distance(p, glm::dvec3(keys[i], 0.0));
        std::printf("P(%d) = (%g, %g), expected (%g, %g)\n", i, p.x, p.y, keys[i].x, keys[i].y);
        if (!(err < 1e-9)) ++failures;
    }
    if (curve.segments() != 3 || curve.dim() != 2) {
        std::printf("unexpected shape: %d segments, dim %d\n", curve.segments(), curve.dim());
        ++failures;
    }
    std::printf(failures ? "consumer: FAILED\n" : "consumer: ok\n");
    return failures ? 1 : 0;
}
