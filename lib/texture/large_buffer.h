// A fixed-size, uninitialised array for the hatch texture generator's megabyte buffers, backed
// by transparent huge pages where the kernel offers them (madvise(MADV_HUGEPAGE)). At 1024² the
// 4 KiB page faults of first touching ~16 MB, and zeroing memory about to be overwritten, cost
// more than drawing the field (perf in this VM: page faults and memset ~45 % of `toonc textures`).
// Without huge pages it is an ordinary anonymous mapping; the bytes never depend on which.
#pragma once

#include <cstddef>
#include <type_traits>
#include <utility>

namespace toonc {

// The memory behind a LargeBuffer: from the heap below a megabyte (`*mapped` 0), else a mapping of
// `*mapped` bytes (`bytes` rounded up) aligned to a huge page.
void* map_large_block(size_t bytes, size_t* mapped);
void unmap_large_block(void* block, size_t mapped);

template <class T>
class LargeBuffer {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);

 public:
  explicit LargeBuffer(size_t n) : size_(n) {
    if (n > 0) data_ = static_cast<T*>(map_large_block(n * sizeof(T), &mapped_));
  }
  LargeBuffer(LargeBuffer&& o) noexcept : data_(o.data_), size_(o.size_), mapped_(o.mapped_) {
    o.data_ = nullptr, o.size_ = 0, o.mapped_ = 0;
  }
  LargeBuffer& operator=(LargeBuffer&& o) noexcept {
    if (this != &o) {
      release();
      data_ = o.data_, size_ = o.size_, mapped_ = o.mapped_;
      o.data_ = nullptr, o.size_ = 0, o.mapped_ = 0;
    }
    return *this;
  }
  LargeBuffer(const LargeBuffer&) = delete;
  LargeBuffer& operator=(const LargeBuffer&) = delete;
  ~LargeBuffer() { release(); }

  size_t size() const { return size_; }
  T* data() { return data_; }
  const T* data() const { return data_; }
  T& operator[](size_t i) { return data_[i]; }
  const T& operator[](size_t i) const { return data_[i]; }
  void swap(LargeBuffer& o) noexcept {
    std::swap(data_, o.data_), std::swap(size_, o.size_), std::swap(mapped_, o.mapped_);
  }

 private:
  void release() {
    if (data_) unmap_large_block(data_, mapped_);
    data_ = nullptr;
  }
  T* data_ = nullptr;
  size_t size_ = 0;
  size_t mapped_ = 0;
};

}  // namespace toonc
