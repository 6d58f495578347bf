// Large buffers (a video frame's image surface, its luma plane, a 300 dpi figure's page)
// straight from the kernel, in transparent huge pages where it offers them: faulting in a fresh
// buffer 4 KB page by 4 KB page costs far more than by 2 MB page, and such buffers are megabytes.
// Buffers within a sixteenth of a whole number of 2 MB pages are rounded up to it (a 1080p
// frame's 2.07 MB luma plane: one page); larger ones have their whole 2 MB pages huge and the
// rest in 4 KB pages, so that resident memory grows by little; the rest come from calloc.
#pragma once

#include <cstddef>
#include <new>

namespace kyvadlo {

// Memory for `bytes`, zeroed (mapped afresh, or calloc's); throws std::bad_alloc.
void* huge_pages_allocate(std::size_t bytes);
// Gives back what huge_pages_allocate(bytes) gave, for the same `bytes`.
void huge_pages_free(void* p, std::size_t bytes) noexcept;
// Whether `bytes` is mapped in huge pages (else it is calloc's).
bool huge_pages_worth_it(std::size_t bytes);

// For std::vector: the same rules, element by element.
template <class T>
struct huge_page_allocator {
    using value_type = T;
    huge_page_allocator() = default;
    template <class U>
    huge_page_allocator(const huge_page_allocator<U>&) noexcept {}
    T* allocate(std::size_t n) { return static_cast<T*>(huge_pages_allocate(n * sizeof(T))); }
    void deallocate(T* p, std::size_t n) noexcept { huge_pages_free(p, n * sizeof(T)); }
    template <class U>
    bool operator==(const huge_page_allocator<U>&) const noexcept { return true; }
};

}  // namespace kyvadlo
