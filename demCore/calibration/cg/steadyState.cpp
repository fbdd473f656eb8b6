#include "cg/steadyState.hpp"
#include "cg/timeSeries.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace demcore
{
namespace calibration
{

SteadyStateSeries steadyStateSeries(const SnapshotFile& file)
{
    SteadyStateSeries s;
    const ParticleTable& pt = file.particles();
    const std::int8_t moving = static_cast<std::int8_t>(ParticleKind::fixedMoving);
    for (const SnapshotEntry& e : file.entries())
    {
        const Snapshot snap = file.read(e);
        double ek = 0;
        for (std::size_t i = 0; i < pt.size(); ++i)
        {
            if (pt.isFree(i)) ek += 0.5*pt.mass[i]*snap.velocity[i].squaredNorm();
        }
        double torque = 0;
        for (std::size_t q = 0; q < snap.contactI.size(); ++q)
        {
            const std::size_t i = static_cast<std::size_t>(snap.contactI[q]);
            const std::int32_t j = snap.contactJ[q];
            const Eigen::Vector3d& x = snap.contactPoint[q];
            const Eigen::Vector3d& f = snap.contactForce[q];   // on i from j
            const double tz = x.x()*f.y() - x.y()*f.x();        // (x cross f)_z
            if (j >= 0 && pt.kind[std::size_t(j)] == moving && pt.isFree(i))
                torque -= tz;        // on the driver j
            else if (pt.kind[i] == moving && j >= 0 && pt.isFree(std::size_t(j)))
                torque += tz;        // on the driver i
        }
        s.time.push_back(e.time);
        s.torque.push_back(torque);
        s.kineticEnergy.push_back(ek);
    }
    return s;
}


double plateauStart
(
    const std::vector<double>& t,
    const std::vector<double>& x,
    std::string& why
)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::size_t n = x.size();
    if (n < 12 || t.size() != n)
    {
        why = std::to_string(n) + " snapshots (need 12)";
        return nan;
    }
    // the plateau: the last third, a straight line fitted to it; its
    // residuals give the noise s and its autocorrelation time tau
    const std::size_t k0 = 2*n/3, nl = n - k0;
    double tm = 0, m = 0;
    for (std::size_t k = k0; k < n; ++k)
    {
        tm += t[k]/double(nl);
        m += x[k]/double(nl);
    }
    double stt = 0, sxt = 0;
    for (std::size_t k = k0; k < n; ++k)
    {
        stt += (t[k] - tm)*(t[k] - tm);
        sxt += (t[k] - tm)*(x[k] - m);
    }
    const double slope = stt > 0 ? sxt/stt : 0;
    std::vector<double> res;
    for (std::size_t k = k0; k < n; ++k)
        res.push_back(x[k] - m - slope*(t[k] - tm));
    const double s = sampleStdDev(res);
    if (!(s > 0))
    {
        why = "constant series";
        return t.front();
    }
    const double tau = std::max(1.0, integratedAutocorrelationTime({res}));
    const double seSlope = s*std::sqrt(tau/stt);
    if (std::abs(slope) > 3*seSlope)
    {
        std::ostringstream os;
        os.precision(3);
        os << "no plateau: the last third still drifts (slope " << slope
           << " per s, 3 standard errors " << 3*seSlope << ")";
        why = os.str();
        return nan;
    }
    const std::size_t b = std::max<std::size_t>(2, std::size_t(std::ceil(2*tau)));
    const double tol = 4*s*std::sqrt(tau/double(b));
    // the last block outside the band; the plateau starts after it
    std::size_t start = 0;
    for (std::size_t k0 = 0; k0 + b <= n; k0 += b)
    {
        double mb = 0;
        for (std::size_t k = k0; k < k0 + b; ++k) mb += x[k]/double(b);
        if (std::abs(mb - m) > tol) start = k0 + b;
    }
    if (start >= 2*n/3)
    {
        why = "the plateau's band is reached only in the last third";
        return nan;
    }
    why.clear();
    return t[start];
}


SteadyState detectSteadyState(const SnapshotFile& file)
{
    SteadyState r;
    const SteadyStateSeries s = steadyStateSeries(file);
    std::string wt, wk;
    r.tTorque = plateauStart(s.time, s.torque, wt);
    r.tKinetic = plateauStart(s.time, s.kineticEnergy, wk);
    std::ostringstream os;
    os.precision(4);
    os << "steady state: torque on the driving particles from t = ";
    if (std::isnan(r.tTorque)) os << "- (" << wt << ")"; else os << r.tTorque << " s";
    os << ", kinetic energy from t = ";
    if (std::isnan(r.tKinetic)) os << "- (" << wk << ")"; else os << r.tKinetic << " s";
    r.found = !std::isnan(r.tTorque) && !std::isnan(r.tKinetic);
    if (r.found)
    {
        r.tStart = std::max(r.tTorque, r.tKinetic);
        os << ": from t = " << r.tStart << " s";
    }
    else
    {
        os << ": not found";
    }
    r.message = os.str();
    return r;
}

} // namespace calibration
} // namespace demcore
