// Storage chosen at compile time: Capacity == 0 gives a growable std::vector, Capacity > 0 a
// std::array that never touches the heap (for firmware). Both expose the same small interface;
// resize() beyond a fixed capacity fails instead of allocating.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <type_traits>
#include <vector>

#include "scara_planner/status.hpp"

namespace scara_planner {

/// A sequence of T with a fixed capacity: a std::array that never touches the heap (the
/// growable variant is Buffer<T, 0>). Operations that would exceed the capacity fail.
template <typename T, std::size_t Capacity>
class Buffer {
 public:
  /// @name Capacity
  /// @{

  /// kFixed: true for this static variant; capacity(): the most elements it holds.
  static constexpr bool kFixed = true;
  static constexpr std::size_t capacity() { return Capacity; }
  /// @}

  /// Sets the size; returns false (and leaves the buffer unchanged) when n exceeds the capacity.
  [[nodiscard]] bool resize(std::size_t n) {
    if (n > Capacity) return false;
    size_ = n;
    return true;
  }
  /// Room for n elements without a failure later: true iff n <= Capacity.
  [[nodiscard]] bool reserve(std::size_t n) const { return n <= Capacity; }
  /// Appends v; returns false (and leaves the buffer unchanged) when it is full.
  [[nodiscard]] bool pushBack(const T& v) {
    if (size_ >= Capacity) return false;
    data_[size_++] = v;
    return true;
  }
  /// @name Vector-like access
  /// @{

  /// As std::vector's; an index or an empty buffer is checked by SCARA_PLANNER_ASSERT.
  void popBack() { SCARA_PLANNER_ASSERT(size_ > 0); --size_; }
  void clear() { size_ = 0; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }
  T& operator[](std::size_t i) { SCARA_PLANNER_ASSERT(i < size_); return data_[i]; }
  const T& operator[](std::size_t i) const { SCARA_PLANNER_ASSERT(i < size_); return data_[i]; }
  T* begin() { return data_.data(); }
  T* end() { return data_.data() + size_; }
  const T* begin() const { return data_.data(); }
  const T* end() const { return data_.data() + size_; }
  T& back() { return (*this)[size_ - 1]; }
  const T& back() const { return (*this)[size_ - 1]; }
  /// @}

 private:
  std::array<T, Capacity> data_{};
  std::size_t size_ = 0;
};

/// The growable variant of Buffer (Capacity 0): a std::vector; resize and pushBack always succeed.
template <typename T>
class Buffer<T, 0> {
 public:
  /// @name Capacity
  /// @{

  /// kFixed: false for this growable variant; capacity(): unbounded (SIZE_MAX).
  static constexpr bool kFixed = false;
  static constexpr std::size_t capacity() { return static_cast<std::size_t>(-1); }
  /// @}

  /// Sets the size (allocates as needed); always true.
  [[nodiscard]] bool resize(std::size_t n) {
    data_.resize(n);
    return true;
  }
  /// Allocates room for n elements (std::vector::reserve); always true.
  [[nodiscard]] bool reserve(std::size_t n) {
    data_.reserve(n);
    return true;
  }

  /// Appends v (allocates as needed); always true.
  [[nodiscard]] bool pushBack(const T& v) {
    data_.push_back(v);
    return true;
  }
  /// @name Vector-like access
  /// @{

  /// As std::vector's; an index or an empty buffer is checked by SCARA_PLANNER_ASSERT.
  void popBack() { SCARA_PLANNER_ASSERT(!data_.empty()); data_.pop_back(); }
  void clear() { data_.clear(); }
  std::size_t size() const { return data_.size(); }
  bool empty() const { return data_.empty(); }
  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }
  T& operator[](std::size_t i) { SCARA_PLANNER_ASSERT(i < data_.size()); return data_[i]; }
  const T& operator[](std::size_t i) const { SCARA_PLANNER_ASSERT(i < data_.size()); return data_[i]; }
  T* begin() { return data_.data(); }
  T* end() { return data_.data() + data_.size(); }
  const T* begin() const { return data_.data(); }
  const T* end() const { return data_.data() + data_.size(); }
  T& back() { return data_.back(); }
  const T& back() const { return data_.back(); }
  /// @}

 private:
  std::vector<T> data_;
};

/// Scratch array whose elements need no initialisation (search state is written before it is
/// read). The dynamic variant allocates without value-initialising, so pages of a large grid
/// that a search never touches are never made resident.
template <typename T, std::size_t Capacity>
class ScratchArray {
  static_assert(std::is_trivially_default_constructible<T>::value, "scratch needs trivial T");

 public:
  /// True when n elements fit the fixed capacity (nothing is allocated).
  [[nodiscard]] bool reserve(std::size_t n) { return n <= Capacity; }
  /// @name Element access
  /// @{

  /// The first element; elements hold whatever was last written (never initialised).
  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }
  /// @}

 private:
  std::array<T, Capacity> data_;
};

/// The growable variant of ScratchArray (Capacity 0): heap storage, allocated without
/// initialisation.
template <typename T>
class ScratchArray<T, 0> {
  static_assert(std::is_trivially_default_constructible<T>::value, "scratch needs trivial T");

 public:
  /// Makes room for n elements (allocating when larger than before, keeping nothing); true.
  [[nodiscard]] bool reserve(std::size_t n) {
    if (n <= capacity_) return true;
    data_.reset(new T[n]);  // default-initialised: no writes, pages stay untouched
    capacity_ = n;
    return true;
  }
  /// @name Element access
  /// @{

  /// The first element; elements hold whatever was last written (never initialised).
  T* data() { return data_.get(); }
  const T* data() const { return data_.get(); }
  /// @}

 private:
  std::unique_ptr<T[]> data_;
  std::size_t capacity_ = 0;
};

}  // namespace scara_planner
