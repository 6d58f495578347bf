#include "sim/spectrum_peaks.hpp"

#include "sim/simulate.hpp"
#include "sim/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

namespace kyvadlo::sim {

namespace {
constexpr double pi = std::numbers::pi;
// How far a refined tone's position may be off, in bins, for its leakage: well above the
// position errors found (under 0.01 bins for lines 100 times above their leakage).
constexpr double position_slack = 0.05;

// A complex exponential x bins above bin k gives X_k = S(x) under the periodic Hann window
// w_j = 1/2 - e^(i theta_j)/4 - e^(-i theta_j)/4: with D(x) = sum_j e^(2 pi i x j/n)
// = e^(i pi x (n-1)/n) sin(pi x) / sin(pi x/n), S(x) = D(x)/2 - D(x+1)/4 - D(x-1)/4
// = sin(pi x) e^(i pi x (n-1)/n) B(x), the bracket B smooth in x. Returns |B(x)| / sum w: the
// response over |sin(pi x)|, so an envelope that bounds it. x not an integer.
double hann_envelope(double x, std::size_t n) {
    const double nn = double(n);
    const std::complex<double> turn = std::polar(1.0, pi * (nn - 1) / nn);
    const std::complex<double> b = 0.5 / std::sin(pi * x / nn) + 0.25 * turn / std::sin(pi * (x + 1) / nn) +
                                   0.25 * std::conj(turn) / std::sin(pi * (x - 1) / nn);
    return std::abs(b) / (0.5 * nn);
}

// Bins apart, folded into (-n/2, n/2]: the FFT's bins are periodic in n.
double fold(double d, std::size_t n) { return d - double(n) * std::round(d / double(n)); }

// The sinusoid (position in bins, amplitude) that gives bins k-1, k, k+1 the values a[0..2]:
// its offset from k solved from the larger neighbour's ratio to bin k, R(1 - d) / R(d), which
// rises from 1/2 at d = 0 to 1 at d = 1/2.
struct tone {
    double bin, amplitude;
};
tone refine(std::size_t k, const double (&a)[3], std::size_t n) {
    if (!(a[1] > 0)) return {double(k), 0.0};
    const int side = a[2] >= a[0] ? 1 : -1;
    const double ratio = (side > 0 ? a[2] : a[0]) / a[1];
    double lo = 0, hi = 0.5;
    if (ratio <= 0.5) hi = 0;
    else if (ratio >= 1) lo = 0.5;
    for (int i = 0; i < 60 && hi - lo > 1e-16; ++i) {
        const double d = 0.5 * (lo + hi);
        (hann_response(d - 1, n) / hann_response(d, n) < ratio ? lo : hi) = d;
    }
    const double d = 0.5 * (lo + hi);
    return {double(k) + side * d, a[1] / hann_response(d, n)};
}

struct candidate {
    std::size_t k;
    tone t;
};

// The response x bins away from a tone whose position is known to within `slack` bins: the
// sidelobes' |sin(pi x)| taken as large as that uncertainty allows.
double leak_response(double x, double slack, std::size_t n) {
    return std::min(1.0, std::fabs(std::sin(pi * x)) + pi * slack) * hann_envelope(x, n);
}

// What the tones leak into bin b: each at its position and its mirror image at -f (a real
// signal's negative frequency); `self` contributes only its image.
double leakage(double b, const std::vector<candidate>& tones, std::size_t self, std::size_t n, double slack) {
    double sum = 0;
    for (std::size_t i = 0; i < tones.size(); ++i) {
        const auto& t = tones[i].t;
        if (i != self) sum += t.amplitude * leak_response(fold(b - t.bin, n), slack, n);
        sum += t.amplitude * leak_response(fold(b + t.bin, n), slack, n);
    }
    return sum;
}
}  // namespace

double spectrum_default_duration(const model& m) { return 40 * m.time_scale(); }

double spectrum_default_top_hz(const model& m) { return 6 * (std::sqrt(m.g / (m.is_double() ? m.l1 : m.l)) / (2 * pi)); }

std::size_t fft_sample_count(double duration, double top_hz) {
    const double want = 4 * top_hz * duration;
    std::size_t n = 4096;
    while (double(n) < want && n < (std::size_t(1) << 20)) n <<= 1;
    return n;
}

double hann_response(double offset, std::size_t n) {
    const double r = std::round(offset);
    if (offset == r) {  // on a bin: D(m) is n where m = 0 (mod n), else 0
        const long long m = (static_cast<long long>(r) % static_cast<long long>(n) + static_cast<long long>(n)) %
                            static_cast<long long>(n);
        if (m == 0) return 1;
        return m == 1 || m == static_cast<long long>(n) - 1 ? 0.5 : 0.0;
    }
    return std::fabs(std::sin(pi * offset)) * hann_envelope(offset, n);
}

std::vector<spectral_peak> spectral_peaks(std::span<const double> amp, double duration, std::size_t max_peaks,
                                          double bin_error) {
    std::vector<spectral_peak> out;
    if (amp.size() < 8 || max_peaks == 0) return out;
    const std::size_t n = 2 * (amp.size() - 1);
    const double top = *std::max_element(amp.begin(), amp.end());
    // The FFT's own rounding, about log2(n) ulps of the largest bin.
    const double floor = 64 * std::numeric_limits<double>::epsilon() * top + bin_error;
    std::vector<candidate> local;
    for (std::size_t k = 2; k + 2 < amp.size(); ++k)
        if (amp[k] > amp[k - 1] && amp[k] >= amp[k + 1] && amp[k] > floor) local.push_back({k, {}});
    // Only the largest 16 keep of them (by their bins) are looked at: each costs a pass over
    // those kept, and the smaller ones of a long, noisy record are its noise.
    const std::size_t keep = 4 * max_peaks + 20;
    const auto by_bin = [&](const candidate& x, const candidate& y) { return amp[x.k] > amp[y.k]; };
    if (local.size() > 16 * keep) {
        std::nth_element(local.begin(), local.begin() + std::ptrdiff_t(16 * keep), local.end(), by_bin);
        local.resize(16 * keep);
    }
    for (auto& c : local) {
        const double a[3] = {amp[c.k - 1], amp[c.k], amp[c.k + 1]};
        c.t = refine(c.k, a, n);
    }
    std::sort(local.begin(), local.end(), [](const candidate& x, const candidate& y) { return x.t.amplitude > y.t.amplitude; });
    // Largest first: a peak counts where it is 3 bins or more from every larger one (Hann's main
    // lobe is 4 bins wide) and stands 4 times above what they leak into its bin. A few more
    // than are asked for are kept, for their leakage into those reported.
    std::vector<candidate> kept;
    for (const auto& c : local) {
        if (kept.size() == keep) break;
        bool apart = true;
        for (const auto& k : kept) apart = apart && std::fabs(double(k.k) - double(c.k)) >= 3;
        // (the leakage at any position, slack 1: the envelope)
        if (apart && amp[c.k] > 4 * (leakage(double(c.k), kept, kept.size(), n, 1.0) + floor)) kept.push_back(c);
    }
    for (std::size_t j = 0; j < kept.size() && j < max_peaks; ++j) {
        const auto& c = kept[j];
        const double a[3] = {amp[c.k - 1], amp[c.k], amp[c.k + 1]};
        // How far the far neighbour is from a steady sinusoid's: leakage, or a decay's widening.
        // Each bin is uncertain by the larger of that misfit and the leakage bound (the misfit of
        // an undamped line is its leakage, counted once).
        const double d = c.t.bin - double(c.k);
        const double far = a[1] * hann_response(std::fabs(d) + 1, n) / hann_response(d, n);
        const double misfit = std::fabs((d >= 0 ? a[0] : a[2]) - far);
        double err[3];
        for (int i = 0; i < 3; ++i) err[i] = floor + std::max(misfit, leakage(double(c.k) + i - 1, kept, j, n, position_slack));
        // The largest change of the refined tone over the corners of the bins' uncertainty box.
        double dbin = 0, damp = 0;
        for (int corner = 0; corner < 8; ++corner) {
            double b[3];
            for (int i = 0; i < 3; ++i) b[i] = std::max(0.0, a[i] + ((corner >> i) & 1 ? err[i] : -err[i]));
            const tone t = refine(c.k, b, n);
            dbin = std::max(dbin, std::fabs(t.bin - c.t.bin));
            damp = std::max(damp, std::fabs(t.amplitude - c.t.amplitude));
        }
        out.push_back({c.t.bin / duration, c.t.amplitude, dbin / duration, damp, double(c.k) / duration, a[1]});
    }
    std::sort(out.begin(), out.end(), [](const spectral_peak& x, const spectral_peak& y) { return x.hz < y.hz; });
    return out;
}

fft_spectrum fft_spectrum_of(const model& m, const initial_state& s, double duration, std::size_t samples, double tol,
                             std::size_t max_peaks) {
    fft_spectrum r;
    r.duration = duration;
    r.samples = samples;
    r.tol = tol;
    std::vector<double> times(samples);
    for (std::size_t j = 0; j < samples; ++j) times[j] = duration * double(j) / double(samples);
    integrate_options o;
    o.tol = tol;
    const trajectory tr = simulate(m, s, times, o);
    r.integration_error = tr.component_error[0];
    std::vector<double> phi(samples);
    for (std::size_t j = 0; j < samples; ++j) phi[j] = tr.x[j][0];
    r.amplitudes = hann_amplitudes(phi);
    // An error e(t) of the samples, |e| <= E, moves a bin by at most 2 E (window-weighted), and
    // removing the mean by as much again.
    r.peaks = spectral_peaks(r.amplitudes, duration, max_peaks, 4 * r.integration_error);
    return r;
}

}  // namespace kyvadlo::sim
