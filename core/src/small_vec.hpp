// SPDX-License-Identifier: MIT
// Internal: a vector whose first N elements live inside it.
#pragma once

#include <cstddef>
#include <vector>

namespace inbetween {
namespace detail {

// A vector whose first N elements live inside it: length() of a curve with a few low-degree
// segments makes no heap allocation (in WASM a malloc/free pair costs as much as several
// speed evaluations).
template <class T, std::size_t N>
class SmallVec {
public:
    std::size_t size() const { return n_; }
    T* data() { return heap_.empty() ? inline_ : heap_.data(); }
    const T* data() const { return heap_.empty() ? inline_ : heap_.data(); }
    T& operator[](std::size_t i) { return data()[i]; }
    const T& operator[](std::size_t i) const { return data()[i]; }
    void resize(std::size_t n) {
        if (n > N || !heap_.empty()) {
            if (heap_.empty()) heap_.assign(inline_, inline_ + n_);
            heap_.resize(n);
        }
        n_ = n;
    }
    void push_back(const T& v) {
        resize(n_ + 1);
        data()[n_ - 1] = v;
    }

private:
    T inline_[N];
    std::vector<T> heap_;
    std::size_t n_ = 0;
};

}  // namespace detail
}  // namespace inbetween
