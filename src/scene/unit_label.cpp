#include "scene/unit_label.hpp"

namespace kyvadlo::scene {

std::string unit_label(std::string_view name, std::string_view unit, const render::style& st) {
    if (unit.empty()) return std::string(name);
    const bool round = st.brackets == render::unit_brackets::round;
    std::string out(name);
    if (!out.empty()) out += ' ';
    out += round ? '(' : '[';
    out += unit;
    out += round ? ')' : ']';
    return out;
}

}  // namespace kyvadlo::scene
