// The double pendulum's flip-time map: for starts from rest at (phi0, gamma0), the time until
// either arm first flips over the top (|phi| or |gamma| reaches pi). Starts whose energy cannot
// reach a flip are decided from the energy, without integrating.
#pragma once

#include "sim/params.hpp"

#include <cstddef>
#include <vector>

namespace kyvadlo::sim {

// True when a start from rest at (phi0, gamma0) has too little energy for either arm ever to
// pass over the top: E0 < min(V(0, pi), V(pi, 0)), V = -(m1+m2) g l1 cos phi - m2 g l2 cos gamma.
bool flip_impossible(const model& m, double phi0, double gamma0);

// The first time in (0, t_max] at which |phi| or |gamma| reaches pi (refined on dense output),
// or a negative number when none does (or flip_impossible).
double flip_time(const model& m, double phi0, double gamma0, double t_max, double tol);

struct flip_map {
    int size = 0;                 // size x size starts, cell centres of [-pi, pi]^2
    std::vector<double> t_flip;   // row-major [j * size + i]: phi0 = centre(i), gamma0 = centre(j); < 0: no flip
    std::size_t integrated = 0;   // starts integrated
    std::size_t mirrored = 0;     // starts that needed an integration, taken from the start at (-phi0, -gamma0)
    double seconds = 0;           // wall time
    int threads = 1;
};

double flip_map_angle(int size, int index);  // the cell centre (2 index + 1 - size) pi / size

// How long a start is followed unless asked otherwise: 100 time units sqrt(l1/g).
double default_flip_t_max(const model& m);

// Computes the map on `threads` threads (0: one per core); the result does not depend on it.
// Rows [row0, row1) of the map only (row1 < 0: to the last); the other rows stay -1 (for
// shards: a cell's value does not depend on the band, so a band equals the same rows of the
// whole map).
flip_map compute_flip_map(const model& m, int size, double t_max, double tol, int threads, int row0 = 0, int row1 = -1);

}  // namespace kyvadlo::sim
