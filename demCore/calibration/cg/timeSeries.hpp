// demCore calibration: the statistics of correlated time series behind the
// calibration's error bars.
//
// Integrated autocorrelation time (Sokal 1997, "Monte Carlo methods in
// statistical mechanics", Sec. 3): for series x_t of length T with mean
// xbar and normalised autocorrelation rho(k) = C(k)/C(0),
//     C(k) = 1/(T - k) sum_{t < T-k} (x_t - xbar)(x_{t+k} - xbar),
//     tau_int(M) = 1 + 2 sum_{k=1}^{M} rho(k),
// summed up to the window M, the smallest M with M >= c tau_int(M)
// (c = 5), at most T/2. The variance of the mean of T samples is then
// about Var(x) tau_int / T, so tau_int is the spacing of independent
// samples. The mean's own variance biases the estimate by the factor
// 1 - (2M + 1)/T; it is divided out (at most a factor 2). CHOICE: for many
// series of one kind (the cells of a field),
// rho(k) is the mean of their normalised autocorrelations (each cell's own
// variance), one tau for the field; a series of constant values is left out.
//
// Moving-block bootstrap, circular (Kuensch 1989; Politis & Romano 1992):
// a resample of T slices is ceil(T / L) blocks of L consecutive slices,
// each starting at a uniformly drawn slice, wrapping around the end. It is
// given as weights w_s = how often slice s is taken (sum ceil(T/L) L),
// so a statistic of a weighted average (a coarse-grained field) is
// evaluated on the resample without copying data. The blocks carry the
// serial correlation up to their length: for an AR(1) series the
// bootstrap variance of the mean is low by about tau_int/(2L), so L =
// 3 tau_int leaves about -8 % on the standard error (measured in
// testTimeSeries), while keeping T/L blocks for a short window.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace demcore
{
namespace calibration
{

//- tau_int of the mean normalised autocorrelation of the series (all of
//  length T >= 4; shorter or constant ones are skipped); window: the M
//  used. No usable series: 0
double integratedAutocorrelationTime
(
    const std::vector<std::vector<double>>& series,
    std::size_t* window = nullptr
);

//- The bootstrap block length for tau_int (in samples): CHOICE
//  L = max(1, ceil(3 tau_int)), at most T/2 (so at least two blocks)
std::size_t blockLength(double tauInt, std::size_t nSamples);

//- One circular moving-block resample of nSamples, blocks of length L, as
//  weights per sample
std::vector<double> movingBlockWeights
(
    std::size_t nSamples,
    std::size_t L,
    std::mt19937_64& rng
);

//- Standard deviation of values (n - 1 in the denominator); NaN for n < 2
double sampleStdDev(const std::vector<double>& v);

//- The q-quantile (0 <= q <= 1) of values, linear interpolation; NaN when
//  empty
double quantile(std::vector<double> v, double q);

} // namespace calibration
} // namespace demcore
