#include "scene/model_reader.hpp"

#include "core/error.hpp"
#include "scene/keys.hpp"

namespace kyvadlo::scene {

sim::model read_model(const table_reader& m, const sim::model& base, bool driven_allowed) {
    sim::model out;
    std::vector<std::string> names{"linear", "linear-damped", "simple", "damped", "double"};
    if (driven_allowed) {
        names.push_back("driven");
        names.push_back("linear-driven");
    }
    out.kind = *sim::parse_model_kind(m.choice("kind", std::string(sim::to_string(base.kind)), names));
    // Each parameter through its declaration ([model]), defaulting to the base model's.
    const auto read = [&](const char* key, double def) { return m.quantity(key_of(model_table(), key), def); };
    out.l = read("l", base.l);
    out.g = read("g", base.g);
    out.c = read("c", out.is_damped() ? base.c : 0.0);
    out.m1 = read("m1", base.m1);
    out.m2 = read("m2", base.m2);
    out.l1 = read("l1", base.l1);
    out.l2 = read("l2", base.l2);
    if (out.c > 0 && !out.is_damped()) m.fail("c", "damping needs kind = \"linear-damped\", \"damped\", \"driven\" or \"linear-driven\"");
    if (out.is_driven()) {
        out.drive = read("drive", base.drive);
        out.omega_drive = read("omega_drive", base.omega_drive);
        out.drive_phase = read("drive_phase", base.drive_phase);
    } else {
        for (const char* key : {"drive", "omega_drive", "drive_phase", "drive_steps"})
            if (m.has(key)) m.fail(key, "a drive needs kind = \"driven\" or \"linear-driven\"");
    }
    // The combinations (g with l, c with g/l, ...) as the command line checks them, said at the key.
    try {
        sim::validate(out);
    } catch (const value_error& e) {
        m.fail(e.name(), "allowed: " + e.allowed());
    }
    return out;
}

std::vector<sim::drive_step> read_drive_steps(const table_reader& m, const sim::model& model, bool animation) {
    std::vector<sim::drive_step> out;
    const auto* n = m.node("drive_steps");
    if (!n) return out;
    // A figure's panels each show one drive: the steps are a motion's, shown as it goes.
    if (!animation) m.fail("drive_steps", "steps of the drive are shown by an animation (a scene with [video])");
    const auto* arr = n->as_array();
    if (!arr || arr->empty() || arr->size() > 1000) m.fail("drive_steps", "expected 1 to 1000 [drive period, amplitude] pairs, e.g. [[60, 1.45]]");
    for (const auto& e : *arr) {
        const auto* pair = e.as_array();
        const toml::node* first = pair && pair->size() == 2 ? pair->get(0) : nullptr;
        const toml::node* second = pair && pair->size() == 2 ? pair->get(1) : nullptr;
        const auto* period = first ? first->as_integer() : nullptr;
        if (!period || !second) m.fail_at(e, "drive_steps", "expected [drive period, amplitude], the period a whole number, e.g. [60, 1.45]");
        sim::drive_step s{long(period->get()), m.quantity_of(*second, "drive_steps", quantity::plain)};
        out.push_back(s);
        try {
            sim::validate_drive_steps(model, out);
        } catch (const value_error& err) {
            m.fail_at(e, "drive_steps", "allowed: " + err.allowed());
        }
    }
    return out;
}

}  // namespace kyvadlo::scene
