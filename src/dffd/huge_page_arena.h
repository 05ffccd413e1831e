#pragma once
// Memory for a full freeze's rows: tens of megabytes written once. Taken in large chunks the kernel
// is asked to back with huge pages, because one page fault per 4 KiB costs as much as the rows'
// computation on the machines handrig is measured on. Freed all at once with the arena.
#include <cstddef>
#include <memory_resource>
#include <mutex>
#include <vector>

namespace handrig {

/// A thread-safe bump allocator over huge-page-advised chunks; deallocation is a no-op.
class HugePageArena : public std::pmr::memory_resource {
 public:
  HugePageArena() = default;
  HugePageArena(const HugePageArena&) = delete;
  HugePageArena& operator=(const HugePageArena&) = delete;
  ~HugePageArena() override;

 private:
  struct Chunk {
    std::byte* data;
    std::size_t size;
  };
  std::mutex mutex_;
  std::vector<Chunk> chunks_;
  std::size_t used_ = 0;  // in the last chunk

  void* do_allocate(std::size_t bytes, std::size_t alignment) override;
  void do_deallocate(void*, std::size_t, std::size_t) override {}
  bool do_is_equal(const std::pmr::memory_resource& other) const noexcept override { return this == &other; }
};

}  // namespace handrig
