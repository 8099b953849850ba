#include "texture/large_buffer.h"

#include <sys/mman.h>

#include <cstdint>
#include <new>

namespace toonc {
namespace {

constexpr size_t kHugePage = size_t(2) << 20;  // x86-64 and arm64 (4 KiB base pages)

size_t round_up(size_t v, size_t to) { return (v + to - 1) / to * to; }

}  // namespace

void* map_large_block(size_t bytes, size_t* mapped) {
  // Below a megabyte the heap is cheaper (it reuses freed memory; a huge page would be zeroed whole).
  if (bytes < kHugePage / 2) {
    *mapped = 0;
    return ::operator new(bytes);
  }
  // Over-map by one huge page and trim, so the block starts on a huge-page boundary: the kernel
  // backs only aligned 2 MiB ranges with huge pages.
  const size_t length = round_up(bytes, kHugePage);
  void* raw = ::mmap(nullptr, length + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  auto start = reinterpret_cast<uintptr_t>(raw), aligned = round_up(start, kHugePage);
  if (aligned > start) ::munmap(raw, aligned - start);
  if (size_t tail = start + length + kHugePage - (aligned + length); tail > 0)
    ::munmap(reinterpret_cast<void*>(aligned + length), tail);
  void* block = reinterpret_cast<void*>(aligned);
#ifdef MADV_HUGEPAGE
  ::madvise(block, length, MADV_HUGEPAGE);  // a hint: ignored where huge pages are off
#endif
  *mapped = length;
  return block;
}

void unmap_large_block(void* block, size_t mapped) {
  if (mapped == 0) ::operator delete(block);
  else ::munmap(block, mapped);
}

}  // namespace toonc
