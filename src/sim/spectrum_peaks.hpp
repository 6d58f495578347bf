// The lines of a motion without a closed-form period (damped, double pendulum), read from the
// Hann-windowed FFT of its integrated angle (spectrum.hpp): each peak's frequency and amplitude
// refined from its three bins by the window's own response, with an error bound.
#pragma once

#include "sim/params.hpp"

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace kyvadlo::sim {

// The spectrum panel's defaults, which `kyvadlo spectrum` takes too: 40 small-swing periods
// (model::time_scale) analysed, and frequencies up to 6 times the linear one, sqrt(g/l)/2pi (the
// upper rod's l1 for the double pendulum).
double spectrum_default_duration(const model& m);
double spectrum_default_top_hz(const model& m);

// The FFT's length for `duration` s of samples: a power of two, at least 4096, that puts the
// Nyquist frequency at least at twice top_hz (at most 2^20). The spectrum panel's rule, with
// top_hz its x axis's end.
std::size_t fft_sample_count(double duration, double top_hz);

// The Hann window's response to a sinusoid `offset` bins from a bin: that bin's value of
// hann_amplitudes over the sinusoid's amplitude (1 at offset 0), for n samples.
double hann_response(double offset, std::size_t n);

struct spectral_peak {
    double hz = 0, amplitude = 0;          // refined: the sinusoid that gives the three bins
    double hz_error = 0, amplitude_error = 0;
    double bin_hz = 0, bin_amplitude = 0;  // the largest bin, as hann_amplitudes reads it
};

// The peaks of an amplitude spectrum (hann_amplitudes of n samples over `duration` s), largest
// first, at most max_peaks, a peak kept only where it stands above what the larger ones leak
// into it; returned sorted by frequency. Each of a peak's three bins is taken as uncertain by
// `bin_error` rad (the samples' own error, scaled by the window) and the FFT's rounding, plus
// the larger of the leakage of every other peak and of every mirror image at -f, and of how far
// the bins are from a steady sinusoid's (a decaying one's are wider); the errors are the
// largest change of the refined values over the corners of that box.
std::vector<spectral_peak> spectral_peaks(std::span<const double> amp, double duration, std::size_t max_peaks,
                                          double bin_error);

struct fft_spectrum {
    std::vector<spectral_peak> peaks;  // sorted by frequency
    double duration = 0;               // s
    std::size_t samples = 0;
    double tol = 0;                    // the integration's tolerance
    double integration_error = 0;      // its estimated error of phi, rad
    std::vector<double> amplitudes;    // every bin, k / duration Hz
};

// phi(t) of model m from s integrated (sim::simulate, auto method, tol) at `samples` times
// k duration / samples, through hann_amplitudes, and its peaks.
fft_spectrum fft_spectrum_of(const model& m, const initial_state& s, double duration, std::size_t samples,
                             double tol, std::size_t max_peaks);

}  // namespace kyvadlo::sim
