#pragma once
/// Fixed-capacity ring buffer: pushing into a full buffer drops the oldest element.

#include <cstddef>
#include <vector>

#include "dmsnav/core/error.hpp"

namespace dmsnav {

template <typename T>
class RingBuffer {
 public:
  explicit RingBuffer(std::size_t capacity) : storage_(capacity) { DMSNAV_ASSERT(capacity > 0); }

  void push(T value) {
    storage_[(head_ + size_) % storage_.size()] = std::move(value);
    if (size_ < storage_.size()) {
      ++size_;
    } else {
      head_ = (head_ + 1) % storage_.size();
    }
  }
  /// Element i, 0 the oldest.
  const T& operator[](std::size_t i) const {
    DMSNAV_ASSERT(i < size_);
    return storage_[(head_ + i) % storage_.size()];
  }
  const T& front() const { return (*this)[0]; }
  const T& back() const { return (*this)[size_ - 1]; }
  void popFront() {
    DMSNAV_ASSERT(size_ > 0);
    head_ = (head_ + 1) % storage_.size();
    --size_;
  }
  void clear() { head_ = size_ = 0; }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return storage_.size(); }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == storage_.size(); }

 private:
  std::vector<T> storage_;
  std::size_t head_{0};
  std::size_t size_{0};
};

}  // namespace dmsnav
