#include "scene/model_reader.hpp"

#include "core/error.hpp"

namespace kyvadlo::scene {

sim::model read_model(const table_reader& m, const sim::model& base, bool driven_allowed) {
    sim::model out;
    std::vector<std::string> names{"linear", "linear-damped", "simple", "damped", "double"};
    if (driven_allowed) {
        names.push_back("driven");
        names.push_back("linear-driven");
    }
    out.kind = *sim::parse_model_kind(m.choice("kind", std::string(sim::to_string(base.kind)), names));
    out.l = m.quantity("l", quantity::length, base.l, 1e-6, 1e6);
    out.g = m.quantity("g", quantity::acceleration, base.g, 1e-6, 1e6);
    out.c = m.quantity("c", quantity::rate, out.is_damped() ? base.c : 0.0, 0.0, 1e6);
    out.m1 = m.quantity("m1", quantity::mass, base.m1, 1e-9, 1e9);
    out.m2 = m.quantity("m2", quantity::mass, base.m2, 1e-9, 1e9);
    out.l1 = m.quantity("l1", quantity::length, base.l1, 1e-6, 1e6);
    out.l2 = m.quantity("l2", quantity::length, base.l2, 1e-6, 1e6);
    if (out.c > 0 && !out.is_damped()) m.fail("c", "damping needs kind = \"linear-damped\", \"damped\", \"driven\" or \"linear-driven\"");
    if (out.is_driven()) {
        out.drive = m.quantity("drive", quantity::plain, base.drive, 0.0, 1e6);
        out.omega_drive = m.quantity("omega_drive", quantity::angular_velocity, base.omega_drive, 1e-6, 1e6);
        out.drive_phase = m.quantity("drive_phase", quantity::angle, base.drive_phase, -1e6, 1e6);
    } else {
        for (const char* key : {"drive", "omega_drive", "drive_phase"})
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

}  // namespace kyvadlo::scene
