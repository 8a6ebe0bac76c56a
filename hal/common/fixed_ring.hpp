// Fixed-capacity FIFO ring for one thread (the lock-free SPSC variant that
// crosses threads lives with the executive). Never allocates.
#pragma once

#include <array>
#include <cstddef>

namespace navbox {

template <typename T, std::size_t Capacity>
class FixedRing {
 public:
  [[nodiscard]] bool empty() const { return size_ == 0; }
  [[nodiscard]] bool full() const { return size_ == Capacity; }
  [[nodiscard]] std::size_t size() const { return size_; }
  static constexpr std::size_t capacity() { return Capacity; }

  bool push(const T& v) {
    if (full()) return false;
    items_[(head_ + size_) % Capacity] = v;
    ++size_;
    return true;
  }
  T& front() { return items_[head_]; }
  const T& front() const { return items_[head_]; }
  /// i-th element from the front.
  T& at(std::size_t i) { return items_[(head_ + i) % Capacity]; }
  const T& at(std::size_t i) const { return items_[(head_ + i) % Capacity]; }
  void pop() {
    if (size_ == 0) return;
    head_ = (head_ + 1) % Capacity;
    --size_;
  }
  void clear() { head_ = size_ = 0; }

 private:
  std::array<T, Capacity> items_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace navbox
