#include "scene/panel_letters.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace kyvadlo::scene {

std::vector<std::string> panel_letters(const std::vector<std::array<double, 4>>& positions) {
    std::vector<std::size_t> order(positions.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    // Tops that differ by rounding only are one row.
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const auto &pa = positions[a], &pb = positions[b];
        if (std::fabs(pa[1] - pb[1]) > 1e-6) return pa[1] < pb[1];
        return pa[0] < pb[0] - 1e-6;
    });
    std::vector<std::string> letters(positions.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        std::string name;
        for (std::size_t n = k + 1; n > 0; n = (n - 1) / 26) name.insert(name.begin(), char('a' + (n - 1) % 26));
        letters[order[k]] = "(" + name + ")";
    }
    return letters;
}

}  // namespace kyvadlo::scene
