// The [model] table's keys read into a sim::model: the scene's [model], and a panel's own
// inline model table, read by the same code.
#pragma once

#include "scene/toml_reader.hpp"
#include "sim/drive_steps.hpp"
#include "sim/params.hpp"

#include <vector>

namespace kyvadlo::scene {

// Reads kind, l, g, c, m1, m2, l1, l2 of `m` (the keys of model_table()); an absent key keeps
// `base`'s value, except c, which is 0 unless the kind is damped.
// kind = "driven" (and its keys drive, omega_drive, drive_phase) only where `driven_allowed`:
// the scene's [model], whose panels then all take the driven model.
sim::model read_model(const table_reader& m, const sim::model& base, bool driven_allowed = false);

// The scene's [model] drive_steps: [n, A] pairs, from drive period n on the amplitude A, for a
// driven model `model` in an animation (`animation`: the scene has [video]); none when absent.
std::vector<sim::drive_step> read_drive_steps(const table_reader& m, const sim::model& model, bool animation);

}  // namespace kyvadlo::scene
