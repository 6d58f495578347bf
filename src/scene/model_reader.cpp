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
