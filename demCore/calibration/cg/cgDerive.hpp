// demCore calibration, coarse-graining step 4 of 4: fields and derived
// quantities.
//
// From the sums of nSnapshots snapshots (cgAccumulate.hpp): the time-averaged
// fields n = sum n / N, rho = sum m / N, nu = sum vol / N, u = j/(N rho),
// omega = sum w / sum m, grad omega = (grad w - omega grad m)/sum m, the
// kinetic stress sum m v v/N - rho u u and the contact stress sum f b / N.
// Then per cell (deriveRheology, declared in coarseGraining.hpp) the paper's
// shear rate (cylindricalShearRate), p = tr(sym sigma)/3, tau, mu = tau/p,
// I, p*, pg*, Bo, eta* (the rheology core's functions) and the band flags.
#pragma once

#include "cg/cgAccumulate.hpp"
#include "cg/coarseGraining.hpp"

#include <cmath>

namespace demcore
{
namespace calibration
{

//- The paper's shear rate of an axisymmetric azimuthal flow u_phi = r omega,
//  Eq. (s_r): gammaDot = 1/2 sqrt((du_phi/dr - u_phi/r)^2 + (du_phi/dz)^2)
//  = r/2 |grad omega| (half the engineering rate; physics.md Sec. 2)
inline double cylindricalShearRate(double r, double dOmegaDr, double dOmegaDz)
{
    return 0.5*r*std::hypot(dOmegaDr, dOmegaDz);
}

//- The time-averaged fields of res from the sums of nSnapshots snapshots
void fieldsFromSums(const CgSums& sums, double nSnapshots, CgResult& res);

} // namespace calibration
} // namespace demcore
