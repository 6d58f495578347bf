#include "render/series_cycle.hpp"

#include <algorithm>
#include <numeric>

namespace kyvadlo::render {

series_slot series_slot_of(std::size_t colors, std::size_t dashes, int series) {
    const std::size_t p = std::max<std::size_t>(1, colors), d = std::max<std::size_t>(1, dashes);
    // Within a block of lcm(P, D) series the pairs (n mod P, n mod D) are distinct (the Chinese
    // remainder theorem) and are those with colour ≡ dash (mod gcd(P, D)); shifting the dash by
    // the block's index k gives the pairs with colour ≡ dash − k, a class of its own for each of
    // the gcd(P, D) blocks, so the first P·D series use every pair once.
    const std::size_t n = std::size_t(std::max(series, 0)) % (p * d), block = n / std::lcm(p, d);
    return {n % p, (n + block) % d};
}

}  // namespace kyvadlo::render
