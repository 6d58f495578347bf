// The error norm of an explicit method's try, across the state's components.
#pragma once

namespace kyvadlo::sim {

// The larger of two component errors, where a NaN wins (std::fmax drops it): a try whose stages
// overflowed must be rejected, not taken for one without error.
inline double worse(double a, double b) { return b > a || b != b ? b : a; }

}  // namespace kyvadlo::sim
