#include "cg/cgDerive.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace demcore
{
namespace calibration
{

namespace rh = granular::rheology;


void fieldsFromSums(const CgSums& S, double nSnapshots, CgResult& res)
{
    const std::size_t cells = S.cells();
    const double inv = 1.0/nSnapshots;
    res.numberDensity.resize(cells);
    res.density.resize(cells);
    res.solidFraction.resize(cells);
    res.velocity.assign(cells, Eigen::Vector3d::Zero());
    res.angularVelocity.assign(cells, 0);
    res.dOmegaDr.assign(cells, 0);
    res.dOmegaDz.assign(cells, 0);
    res.stressKinetic.assign(cells, Eigen::Matrix3d::Zero());
    res.stressContact.resize(cells);
    res.stress.resize(cells);
    for (std::size_t ci = 0; ci < cells; ++ci)
    {
        res.numberDensity[ci] = S.n[ci]*inv;
        const double rho = S.m[ci]*inv;
        res.density[ci] = rho;
        res.solidFraction[ci] = S.vol[ci]*inv;
        if (rho > 0)
        {
            const Eigen::Vector3d u = S.j[ci]*inv/rho;
            res.velocity[ci] = u;
            const double w = S.w[ci]/S.m[ci];
            res.angularVelocity[ci] = w;
            res.dOmegaDr[ci] = (S.dwdr[ci] - w*S.dmdr[ci])/S.m[ci];
            res.dOmegaDz[ci] = (S.dwdz[ci] - w*S.dmdz[ci])/S.m[ci];
            res.stressKinetic[ci] = S.mvv[ci]*inv - rho*u*u.transpose();
        }
        res.stressContact[ci] = S.contact[ci]*inv;
        res.stress[ci] = res.stressKinetic[ci] + res.stressContact[ci];
    }
}


double deviatoricShearStress(const Eigen::Matrix3d& sigma)
{
    const Eigen::Matrix3d sym = 0.5*(sigma + sigma.transpose());
    const Eigen::Matrix3d dev =
        sym - (sym.trace()/3)*Eigen::Matrix3d::Identity();
    return std::sqrt(0.5*(dev.array()*dev.array()).sum());
}


double shearPlaneStress(const Eigen::Matrix3d& sigma)
{
    return std::hypot(0.5*(sigma(0, 1) + sigma(1, 0)),
                      0.5*(sigma(2, 1) + sigma(1, 2)));
}


void deriveRheology(CgResult& res)
{
    const CgSettings& s = res.settings;
    const std::size_t cells = res.nr*res.nz;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const rh::MaterialProperties& mat = res.material;

    for (auto* v : {&res.gammaDot, &res.p, &res.tau, &res.mu, &res.I,
                    &res.pStar, &res.pgStar, &res.Bo, &res.etaStar,
                    &res.tauShearPlanes, &res.muShearPlanes})
    {
        v->assign(cells, nan);
    }
    res.included.assign(cells, 0);
    res.bandCentre.assign(cells, 0);
    res.criticalState.assign(cells, 0);
    res.gammaDotMax.assign(res.nz, 0);

    double pw = 0, w = 0;
    for (std::size_t iz = 0; iz < res.nz; ++iz)
    {
        for (std::size_t ir = 0; ir < res.nr; ++ir)
        {
            const std::size_t ci = res.index(iz, ir);
            const double r = res.r[ir];
            const Eigen::Matrix3d sig =
                0.5*(res.stress[ci] + res.stress[ci].transpose());
            const double p = sig.trace()/3;
            if (res.solidFraction[ci] >= s.bedSolidFraction)
            {
                pw += p*r;
                w += r;
            }
            if (res.solidFraction[ci] < s.emptySolidFraction)
            {
                continue;
            }
            const double tau = deviatoricShearStress(sig);
            const double tauSp = shearPlaneStress(sig);
            const double tauMu =
                s.shearStress == ShearStress::shearPlanes ? tauSp : tau;
            const double gd = cylindricalShearRate(r, res.dOmegaDr[ci],
                                                   res.dOmegaDz[ci]);
            const rh::ShearRate rate = rh::ShearRate::fromPaperDefinition(gd);
            res.gammaDot[ci] = gd;
            res.p[ci] = p;
            res.tau[ci] = tau;
            res.tauShearPlanes[ci] = tauSp;
            if (p > 0)
            {
                res.mu[ci] = tauMu/p;
                res.muShearPlanes[ci] = tauSp/p;
                res.I[ci] = rh::inertialNumber(rate, p, mat);
                res.pStar[ci] = rh::pressureStiffness(p, mat);
                res.pgStar[ci] = rh::pressureGravity(p, mat);
                res.Bo[ci] = rh::bondNumber(p, mat);
                if (gd > 0)
                {
                    res.etaStar[ci] = rh::dimensionlessViscosity
                    (
                        rh::apparentViscosity(tauMu, rate), mat
                    );
                }
            }
            const double z = res.z[iz];
            const bool inside = r >= s.excludeRBelow && r <= s.excludeRAbove
                             && z >= s.excludeZBelow && z <= s.excludeZAbove;
            if (inside && p > 0 && gd > 0)
            {
                res.included[ci] = 1;
                res.gammaDotMax[iz] = std::max(res.gammaDotMax[iz], gd);
            }
        }
    }
    res.pMean = w > 0 ? pw/w : 0;
    res.globalBondNumber = res.pMean > 0 ? rh::bondNumber(res.pMean, mat) : 0;

    res.nCentre = res.nCritical = res.nIncluded = 0;
    for (std::size_t iz = 0; iz < res.nz; ++iz)
    {
        for (std::size_t ir = 0; ir < res.nr; ++ir)
        {
            const std::size_t ci = res.index(iz, ir);
            if (!res.included[ci])
            {
                continue;
            }
            ++res.nIncluded;
            const double gd = res.gammaDot[ci];
            if (gd > s.criticalFraction*res.gammaDotMax[iz])
            {
                res.criticalState[ci] = 1;
                ++res.nCritical;
            }
            if (gd > s.centreFraction*res.gammaDotMax[iz])
            {
                res.bandCentre[ci] = 1;
                ++res.nCentre;
            }
        }
    }
}

} // namespace calibration
} // namespace demcore
