#include "core/huge_pages.hpp"

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>

namespace kyvadlo {

namespace {
constexpr std::size_t huge = std::size_t(2) << 20;
std::size_t rounded(std::size_t bytes) { return (bytes + huge - 1) / huge * huge; }
}  // namespace

bool huge_pages_worth_it(std::size_t bytes) { return bytes >= huge / 2 && rounded(bytes) - bytes <= bytes / 16; }

void* huge_pages_allocate(std::size_t bytes) {
    if (!huge_pages_worth_it(bytes)) {
        if (void* p = std::calloc(bytes ? bytes : 1, 1)) return p;
        throw std::bad_alloc();
    }
    // A mapping one huge page longer, cut down to the aligned part.
    const std::size_t size = rounded(bytes);
    void* m = ::mmap(nullptr, size + huge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) throw std::bad_alloc();
    const auto start = reinterpret_cast<std::uintptr_t>(m);
    const std::uintptr_t aligned = (start + huge - 1) / huge * huge;
    if (aligned > start) ::munmap(m, aligned - start);
    if (const std::uintptr_t end = start + size + huge; end > aligned + size) ::munmap(reinterpret_cast<void*>(aligned + size), end - aligned - size);
    void* p = reinterpret_cast<void*>(aligned);
    ::madvise(p, size, MADV_HUGEPAGE);  // a hint: where the kernel has none to give, 4 KB pages
    return p;
}

void huge_pages_free(void* p, std::size_t bytes) noexcept {
    if (!p) return;
    if (!huge_pages_worth_it(bytes)) return std::free(p);  // calloc's
    ::munmap(p, rounded(bytes));
}

}  // namespace kyvadlo
