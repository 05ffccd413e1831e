#include "dffd/huge_page_arena.h"

#include <sys/mman.h>

#include <algorithm>
#include <new>

namespace handrig {
namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kChunk = 16 * kHugePage;
}  // namespace

HugePageArena::~HugePageArena() {
  for (const Chunk& c : chunks_) munmap(c.data, c.size);
}

void* HugePageArena::do_allocate(std::size_t bytes, std::size_t alignment) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto fits = [&] {
    if (chunks_.empty()) return false;
    const std::size_t start = (used_ + alignment - 1) / alignment * alignment;
    return start + bytes <= chunks_.back().size;
  };
  if (!fits()) {
    const std::size_t size = std::max(kChunk, (bytes + alignment + kHugePage - 1) / kHugePage * kHugePage);
    void* p = mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    madvise(p, size, MADV_HUGEPAGE);  // advice only: without huge pages it still works
    chunks_.push_back({static_cast<std::byte*>(p), size});
    used_ = 0;
  }
  const std::size_t start = (used_ + alignment - 1) / alignment * alignment;
  used_ = start + bytes;
  return chunks_.back().data + start;
}

}  // namespace handrig
