// Dormand and Prince's explicit Runge-Kutta method of order 8 with an error estimate of orders 5
// and 3 and a dense output of order 7 (DOP853; Hairer, Norsett & Wanner, Solving Ordinary
// Differential Equations I, 2nd ed., section II.10), written for fixed-size states.
//
// Where dopri5 needs many steps (tight tolerances, the double pendulum), 12 evaluations a step
// of order 8 go further than 6 of order 5. The step-size control is Hairer's code's (DOP853 with
// beta = 0): err = |h| E5^2 / sqrt(E5^2 + 0.01 E3^2), with E5 and E3 the two error estimates'
// largest components over the absolute tolerance (the max norm dopri5 uses here too);
// h_new = h clamp(0.9 err^(-1/8), 1/3, 6), no growth right after a rejected try. The error is
// estimated before the step's last evaluation, so a rejected try costs 11 evaluations, not 12.
//
// The dense output needs three more evaluations a step; they are made only when a sample falls
// inside the step (calc_state), so steps without samples cost 12.
//
// The coefficients are the method's published ones, as double (taken from the tableau scipy
// ships, dop853_coefficients.py, printed to round-trip): row s of `a` the weights of stages
// 0..s-1 for stage s, row 12 the solution's weights, rows 13-15 the dense output's extra
// stages; e3 and e5 the error estimates' weights, d the dense output's last four coefficients.
#pragma once

#include "sim/error_norm.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

namespace kyvadlo::sim {

namespace dop853_tableau {
inline constexpr double c[16] = {0.0, 0.05260015195876773, 0.0789002279381516, 0.1183503419072274, 0.2816496580927726, 0.3333333333333333, 0.25, 0.3076923076923077, 0.6512820512820513, 0.6, 0.8571428571428571, 1.0, 1.0, 0.1, 0.2, 0.7777777777777778};
inline constexpr double a[16][16] = {
    {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.05260015195876773, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.0197250569845379, 0.0591751709536137, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.02958758547680685, 0.0, 0.08876275643042054, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.2413651341592667, 0.0, -0.8845494793282861, 0.924834003261792, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.037037037037037035, 0.0, 0.0, 0.17082860872947386, 0.12546768756682242, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.037109375, 0.0, 0.0, 0.17025221101954405, 0.06021653898045596, -0.017578125, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.03709200011850479, 0.0, 0.0, 0.17038392571223998, 0.10726203044637328, -0.015319437748624402, 0.008273789163814023, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.6241109587160757, 0.0, 0.0, -3.3608926294469414, -0.868219346841726, 27.59209969944671, 20.154067550477894, -43.48988418106996, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.47766253643826434, 0.0, 0.0, -2.4881146199716677, -0.590290826836843, 21.230051448181193, 15.279233632882423, -33.28821096898486, -0.020331201708508627, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {-0.9371424300859873, 0.0, 0.0, 5.186372428844064, 1.0914373489967295, -8.149787010746927, -18.52006565999696, 22.739487099350505, 2.4936055526796523, -3.0467644718982196, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {2.273310147516538, 0.0, 0.0, -10.53449546673725, -2.0008720582248625, -17.9589318631188, 27.94888452941996, -2.8589982771350235, -8.87285693353063, 12.360567175794303, 0.6433927460157636, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.054293734116568765, 0.0, 0.0, 0.0, 0.0, 4.450312892752409, 1.8915178993145003, -5.801203960010585, 0.3111643669578199, -0.1521609496625161, 0.20136540080403034, 0.04471061572777259, 0.0, 0.0, 0.0, 0.0},
    {0.056167502283047954, 0.0, 0.0, 0.0, 0.0, 0.0, 0.25350021021662483, -0.2462390374708025, -0.12419142326381637, 0.15329179827876568, 0.00820105229563469, 0.007567897660545699, -0.008298, 0.0, 0.0, 0.0},
    {0.03183464816350214, 0.0, 0.0, 0.0, 0.0, 0.028300909672366776, 0.053541988307438566, -0.05492374857139099, 0.0, 0.0, -0.00010834732869724932, 0.0003825710908356584, -0.00034046500868740456, 0.1413124436746325, 0.0, 0.0},
    {-0.42889630158379194, 0.0, 0.0, 0.0, 0.0, -4.697621415361164, 7.683421196062599, 4.06898981839711, 0.3567271874552811, 0.0, 0.0, 0.0, -0.0013990241651590145, 2.9475147891527724, -9.15095847217987, 0.0},
};
inline constexpr double e3[13] = {-0.18980075407240762, 0.0, 0.0, 0.0, 0.0, 4.450312892752409, 1.8915178993145003, -5.801203960010585, -0.4226823213237919, -0.1521609496625161, 0.20136540080403034, 0.02265179219836082, 0.0};
inline constexpr double e5[13] = {0.01312004499419488, 0.0, 0.0, 0.0, 0.0, -1.2251564463762044, -0.4957589496572502, 1.6643771824549864, -0.35032884874997366, 0.3341791187130175, 0.08192320648511571, -0.022355307863886294, 0.0};
inline constexpr double d[4][16] = {
    {-8.428938276109013, 0.0, 0.0, 0.0, 0.0, 0.5667149535193777, -3.0689499459498917, 2.38466765651207, 2.117034582445028, -0.871391583777973, 2.2404374302607883, 0.6315787787694688, -0.08899033645133331, 18.148505520854727, -9.194632392478356, -4.436036387594894},
    {10.427508642579134, 0.0, 0.0, 0.0, 0.0, 242.28349177525817, 165.20045171727028, -374.5467547226902, -22.113666853125306, 7.733432668472264, -30.674084731089398, -9.332130526430229, 15.697238121770845, -31.139403219565178, -9.35292435884448, 35.81684148639408},
    {19.985053242002433, 0.0, 0.0, 0.0, 0.0, -387.0373087493518, -189.17813819516758, 527.8081592054236, -11.57390253995963, 6.8812326946963, -1.0006050966910838, 0.7777137798053443, -2.778205752353508, -60.19669523126412, 84.32040550667716, 11.99229113618279},
    {-25.69393346270375, 0.0, 0.0, 0.0, 0.0, -154.18974869023643, -231.5293791760455, 357.6391179106141, 93.40532418362432, -37.45832313645163, 104.0996495089623, 29.8402934266605, -43.53345659001114, 96.32455395918828, -39.17726167561544, -149.72683625798564},
};
// The error estimates do not use the last stage (f at the new state): the error is known
// before that evaluation.
static_assert(e3[12] == 0.0 && e5[12] == 0.0);
}  // namespace dop853_tableau

// Sys: void operator()(const std::array<double, N>& x, std::array<double, N>& dxdt, double t).
template <std::size_t N, class Sys>
class dop853_dense {
public:
    using state = std::array<double, N>;

    dop853_dense(Sys sys, double tol) : sys_(std::move(sys)), tol_(tol) {}

    void initialize(const state& x0, double t0, double dt0) {
        x_ = x0;
        t_ = t0;
        dt_ = dt0;
        sys_(x_, k_[12], t_);  // where do_step takes its first stage from
        dense_ready_ = false;
    }

    // One accepted step (rejected tries are retried with a smaller step); returns false where
    // 500 tries in a row were rejected. flatten: the right-hand sides inlined, as in dopri5.
    [[gnu::flatten]] bool do_step() {
        k_[0] = k_[12];  // f at the current state: the last step's final stage, or initialize's
        bool rejected = false;
        for (int tries = 0; tries < 500; ++tries) {
            const double h = dt_, t = t_;
            state tmp;
            stages(h, t, tmp, std::make_index_sequence<11>{});
            double e3 = 0.0, e5 = 0.0;
            for (std::size_t i = 0; i < N; ++i) {
                tmp[i] = x_[i] + h * sum<12>(i, std::make_index_sequence<12>{});
                e3 = worse(e3, std::fabs(sum<16>(i, std::make_index_sequence<12>{})));
                e5 = worse(e5, std::fabs(sum<17>(i, std::make_index_sequence<12>{})));
            }
            e3 /= tol_;
            e5 /= tol_;
            const double den = e5 * e5 + 0.01 * e3 * e3;
            // A try whose stages overflowed (a step far too long for a fast motion) is rejected
            // and shrunk by the most a rejection allows, never taken as an error of 0.
            const double err = !(den < std::numeric_limits<double>::infinity()) ? std::numeric_limits<double>::infinity()
                               : den > 0.0                                       ? std::fabs(h) * e5 * e5 / std::sqrt(den)
                                                                                 : 0.0;
            const double grow = err > 0.0 ? 0.9 * std::pow(err, -1.0 / 8) : 6.0;
            if (!(err <= 1.0)) {
                dt_ = h * std::fmax(1.0 / 3, std::fmin(grow, 1.0));
                rejected = true;
                continue;
            }
            x_old_ = x_;
            t_old_ = t;
            x_ = tmp;
            t_ = t + h;
            sys_(x_, k_[12], t_);
            dense_ready_ = false;
            dt_ = h * std::fmin(rejected ? 1.0 : 6.0, std::fmax(1.0 / 3, grow));
            return true;
        }
        return false;
    }

    // The state at t in [previous_time(), current_time()]. The first call inside a step makes
    // the dense output's three evaluations.
    void calc_state(double t, state& out) {
        if (!dense_ready_) prepare_dense();
        const double th = (t - t_old_) / (t_ - t_old_), ht = 1.0 - th;
        for (std::size_t i = 0; i < N; ++i) {
            const auto& f = f_[i];
            const double p = f[4] + ht * (f[5] + th * f[6]);
            out[i] = x_old_[i] + th * (f[0] + ht * (f[1] + th * (f[2] + ht * (f[3] + th * p))));
        }
    }

    const state& current_state() const { return x_; }
    double current_time() const { return t_; }
    double previous_time() const { return t_old_; }
    double current_time_step() const { return dt_; }

private:
    // sum_j w[Row][j] k_j[i] over j < sizeof...(J), zero weights skipped at compile time; -0.0
    // is the sum's neutral start (x + -0.0 == x for every x, so the compiler drops it).
    template <std::size_t Row, std::size_t... J>
    double sum(std::size_t i, std::index_sequence<J...>) const {
        double s = -0.0;
        ((s = add<Row, J>(s, i)), ...);
        return s;
    }
    template <std::size_t Row, std::size_t J> double add(double s, std::size_t i) const {
        constexpr double w = Row < 16 ? dop853_tableau::a[Row][J]
                             : Row == 16 ? dop853_tableau::e3[J]
                             : Row == 17 ? dop853_tableau::e5[J]
                                         : dop853_tableau::d[Row - 18][J];
        if constexpr (w == 0.0) return s;
        else return s + w * k_[J][i];
    }

    // Stage S of a step of length h from x0 at t0, over the stages before it.
    template <std::size_t S> void stage_at(const state& x0, double h, double t0, state& tmp) {
        for (std::size_t i = 0; i < N; ++i) tmp[i] = x0[i] + h * sum<S>(i, std::make_index_sequence<S>{});
        sys_(tmp, k_[S], t0 + dop853_tableau::c[S] * h);
    }
    template <std::size_t... S> void stages(double h, double t, state& tmp, std::index_sequence<S...>) {
        (stage_at<S + 1>(x_, h, t, tmp), ...);
    }

    void prepare_dense() {
        // Extra stages 13-15 from the step's start, over the step's 13 stages and each other.
        const double h = t_ - t_old_;
        state tmp;
        stage_at<13>(x_old_, h, t_old_, tmp);
        stage_at<14>(x_old_, h, t_old_, tmp);
        stage_at<15>(x_old_, h, t_old_, tmp);
        for (std::size_t i = 0; i < N; ++i) {
            auto& f = f_[i];
            const double dy = x_[i] - x_old_[i];
            f[0] = dy;
            f[1] = h * k_[0][i] - dy;
            f[2] = 2.0 * dy - h * (k_[12][i] + k_[0][i]);
            f[3] = h * sum<18>(i, std::make_index_sequence<16>{});
            f[4] = h * sum<19>(i, std::make_index_sequence<16>{});
            f[5] = h * sum<20>(i, std::make_index_sequence<16>{});
            f[6] = h * sum<21>(i, std::make_index_sequence<16>{});
        }
        dense_ready_ = true;
    }

    Sys sys_;
    double tol_;
    state x_{}, x_old_{};
    std::array<state, 16> k_{};
    std::array<std::array<double, 7>, N> f_{};
    double t_ = 0.0, t_old_ = 0.0, dt_ = 0.0;
    // The last accepted step's stages stay in k_ for the dense output until the next step
    // starts, which takes their last (f at the new state, k_[12]) as its first.
    bool dense_ready_ = false;
};

}  // namespace kyvadlo::sim
