// Scratch arrays for the integrals' inner loops: on the stack up to K
// elements, so that a cell or a mixture of usual size allocates nothing.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace umbra::internal {

template <class T, std::size_t K>
class Scratch {
 public:
  explicit Scratch(std::size_t size) {
    if (size > K) heap_.resize(size);
    data_ = size > K ? heap_.data() : stack_.data();
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  T* data() { return data_; }

 private:
  std::array<T, K> stack_;
  std::vector<T> heap_;
  T* data_ = nullptr;
};

}  // namespace umbra::internal
