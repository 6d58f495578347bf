#include "sim/integrate.hpp"

#include "core/error.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace kyvadlo::sim {

namespace {

// Everything kyvadlo knows about its methods, in one place: the parser, the validation of a
// method against a model and the messages that list what is allowed read this table.
struct method_facts {
    method m;
    std::string_view name;
    int order;               // of the global error; 0: exact, automatic or variable
    bool fixed_step;
    bool dense_output;
    bool double_pendulum;    // applies to the double pendulum
    bool damped;             // applies to c > 0
    std::string_view limit;  // where it applies, said when it is asked for elsewhere
    bool time_dependent;     // takes an equation that depends on t (the driven model)
    std::string_view driven_limit;  // why not, said when it is asked for the driven model
};

constexpr std::array<method_facts, 9> table{{
    {method::automatic, "auto", 0, false, false, true, true, "", true, ""},
    {method::exact, "exact", 0, false, false, false, true,
     "this model has no closed form; exact applies to the linear, linear-damped and simple models", false,
     "the driven pendulum has no closed form; exact applies to the linear-driven model"},
    {method::dopri5, "dopri5", 5, false, true, true, true, "", true, ""},
    {method::dop853, "dop853", 8, false, true, true, true, "", true, ""},
    {method::rosenbrock4, "rosenbrock4", 4, false, true, false, true,
     "rosenbrock4 is written for the single pendulum, whose Jacobian it uses", false,
     "rosenbrock4's stages are written for autonomous equations: they leave out the drive's time derivative"},
    {method::rkf78, "rkf78", 8, false, false, true, true, "", true, ""},
    {method::bulirsch_stoer, "bulirsch-stoer", 0, false, false, true, true, "", true, ""},
    {method::symplectic, "symplectic", 4, true, false, false, false,
     "symplectic needs an undamped single pendulum: the double pendulum's Hamiltonian is not separable, and a damped "
     "model has no symplectic structure", false,
     "symplectic needs a conserved, separable Hamiltonian: the driven pendulum is damped and its drive feeds energy in"},
    {method::rk4, "rk4", 4, true, false, true, true, "", true, ""},
}};

const method_facts& facts(method m) {
    for (const auto& f : table)
        if (f.m == m) return f;
    throw std::logic_error("sim: a method missing from the table");
}

bool applies(const method_facts& f, const method_target& t) {
    if (f.m == method::exact && !t.closed_form) return false;
    return (f.double_pendulum || !t.double_pendulum) && (f.damped || !t.damped);
}

// The closed form takes t as it comes: exact for a driven model that has one (linear-driven).
bool applies_driven(const method_facts& f, const method_target& t) {
    return (f.time_dependent || (f.m == method::exact && t.closed_form)) && applies(f, t);
}

}  // namespace

std::string_view to_string(method m) { return facts(m).name; }

std::optional<method> parse_method(std::string_view name) {
    for (const auto& f : table)
        if (f.name == name) return f.m;
    return std::nullopt;
}

std::string method_names() {
    std::string s;
    for (const auto& f : table) s += (s.empty() ? "" : ", ") + std::string(f.name);
    return s;
}

int nominal_order(method m) { return facts(m).order; }
bool is_fixed_step(method m) { return facts(m).fixed_step; }
bool has_dense_output(method m) { return facts(m).dense_output; }

namespace {
// value_error listing the methods `ok` takes, with the reason `why` gives for `how`.
template <class Ok, class Why> void require(method how, const method_target& t, Ok ok, Why why) {
    const method_facts& f = facts(how);
    if (ok(f, t)) return;
    std::string allowed;
    for (const auto& g : table)
        if (ok(g, t)) allowed += (allowed.empty() ? "" : ", ") + std::string(g.name);
    throw value_error("method", std::string(f.name), fmt::format("{} ({})", allowed, why(f)));
}
}  // namespace

void require_applicable(method how, const method_target& t) {
    require(how, t, applies, [](const method_facts& f) { return f.limit; });
}

void require_applicable_driven(method how, const method_target& t) {
    require(how, t, applies_driven, [](const method_facts& f) { return f.time_dependent ? f.limit : f.driven_limit; });
}

}  // namespace kyvadlo::sim
