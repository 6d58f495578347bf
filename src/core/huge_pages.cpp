#include "core/huge_pages.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>

namespace kyvadlo {

namespace {
constexpr std::size_t huge = std::size_t(2) << 20, small = 4096;
// The part in huge pages: up to a whole number of them where that rounds up by a sixteenth of
// the size at most (a 1080p frame's 2.07 MB luma plane: one page), else down to one.
std::size_t huge_part(std::size_t bytes) {
    const std::size_t up = (bytes + huge - 1) / huge * huge;
    return up - bytes <= bytes / 16 ? up : bytes / huge * huge;
}
// What is mapped: the huge part, or the buffer in 4 KB pages where that is longer.
std::size_t mapped(std::size_t bytes) { return std::max(huge_part(bytes), (bytes + small - 1) / small * small); }
}  // namespace

bool huge_pages_worth_it(std::size_t bytes) { return huge_part(bytes) > 0; }

void* huge_pages_allocate(std::size_t bytes) {
    if (!huge_pages_worth_it(bytes)) {
        if (void* p = std::calloc(bytes ? bytes : 1, 1)) return p;
        throw std::bad_alloc();
    }
    // A mapping one huge page longer, cut down to the aligned part; its huge part is advised
    // huge, a tail past it stays in 4 KB pages.
    const std::size_t size = mapped(bytes);
    void* m = ::mmap(nullptr, size + huge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) throw std::bad_alloc();
    const auto start = reinterpret_cast<std::uintptr_t>(m);
    const std::uintptr_t aligned = (start + huge - 1) / huge * huge;
    if (aligned > start) ::munmap(m, aligned - start);
    if (const std::uintptr_t end = start + size + huge; end > aligned + size) ::munmap(reinterpret_cast<void*>(aligned + size), end - aligned - size);
    void* p = reinterpret_cast<void*>(aligned);
    ::madvise(p, huge_part(bytes), MADV_HUGEPAGE);  // a hint: where the kernel has none to give, 4 KB pages
    return p;
}

void huge_pages_free(void* p, std::size_t bytes) noexcept {
    if (!p) return;
    if (!huge_pages_worth_it(bytes)) return std::free(p);  // calloc's
    ::munmap(p, mapped(bytes));
}

}  // namespace kyvadlo
