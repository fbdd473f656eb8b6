#include "cg/timeSeries.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace demcore
{
namespace calibration
{

double integratedAutocorrelationTime
(
    const std::vector<std::vector<double>>& series,
    std::size_t* window
)
{
    std::size_t T = 0;
    for (const std::vector<double>& x : series)
    {
        T = std::max(T, x.size());
    }
    if (window) *window = 0;
    if (T < 4)
    {
        return 0;
    }
    // mean normalised autocorrelation up to lag T/2
    const std::size_t maxLag = T/2;
    std::vector<double> rho(maxLag + 1, 0.0);
    std::size_t used = 0;
    for (const std::vector<double>& x : series)
    {
        if (x.size() != T) continue;
        double mean = 0;
        for (double v : x) mean += v;
        mean /= double(T);
        std::vector<double> c(maxLag + 1, 0.0);
        for (std::size_t k = 0; k <= maxLag; ++k)
        {
            double s = 0;
            for (std::size_t t = 0; t + k < T; ++t)
            {
                s += (x[t] - mean)*(x[t + k] - mean);
            }
            c[k] = s/double(T - k);
        }
        // constant up to rounding: no information (its normalised
        // autocorrelation would be of the rounding)
        if (!(c[0] > 1e-24*std::max(1.0, mean*mean))) continue;
        for (std::size_t k = 0; k <= maxLag; ++k) rho[k] += c[k]/c[0];
        ++used;
    }
    if (used == 0)
    {
        return 0;
    }
    for (double& v : rho) v /= double(used);
    constexpr double c = 5;
    double tau = 1;
    std::size_t M = 0;
    for (M = 1; M <= maxLag; ++M)
    {
        tau += 2*rho[M];
        if (double(M) >= c*tau) break;
    }
    M = std::min(M, maxLag);
    if (window) *window = M;
    // the mean's own variance biases every C(k) by about -C(0) tau/T:
    // tau_est = tau (1 - (2M + 1)/T) (Sokal 1997, Sec. 3); undone, the
    // factor capped at 2 for short series
    const double bias = std::min(0.5, double(2*M + 1)/double(T));
    return std::max(tau, 1e-3)/(1 - bias);
}


std::size_t blockLength(double tauInt, std::size_t nSamples)
{
    const double L = std::ceil(3*std::max(tauInt, 0.0));
    const std::size_t cap = std::max<std::size_t>(1, nSamples/2);
    return std::min(cap, std::max<std::size_t>(1, std::size_t(L)));
}


std::vector<double> movingBlockWeights
(
    std::size_t n,
    std::size_t L,
    std::mt19937_64& rng
)
{
    if (n == 0 || L == 0 || L > n)
    {
        throw std::invalid_argument("movingBlockWeights: need 0 < L <= n");
    }
    std::vector<double> w(n, 0.0);
    std::uniform_int_distribution<std::size_t> start(0, n - 1);
    const std::size_t blocks = (n + L - 1)/L;
    for (std::size_t b = 0; b < blocks; ++b)
    {
        const std::size_t s = start(rng);
        for (std::size_t k = 0; k < L; ++k) w[(s + k) % n] += 1;
    }
    return w;
}


double sampleStdDev(const std::vector<double>& v)
{
    if (v.size() < 2) return std::numeric_limits<double>::quiet_NaN();
    double m = 0;
    for (double x : v) m += x;
    m /= double(v.size());
    double s = 0;
    for (double x : v) s += (x - m)*(x - m);
    return std::sqrt(s/double(v.size() - 1));
}


double quantile(std::vector<double> v, double q)
{
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    const double pos = std::min(std::max(q, 0.0), 1.0)*double(v.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - double(lo))*(v[hi] - v[lo]);
}

} // namespace calibration
} // namespace demcore
