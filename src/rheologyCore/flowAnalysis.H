/*---------------------------------------------------------------------------*\
    rheologyCore: the generalized granular rheology of Roy, Luding & Weinhart,
    New J. Phys. 19 (2017) 043014. Header-only, plain C++14.
-------------------------------------------------------------------------------
Description
    The paper's flow-analysis formulas of Sec. 5 and 6.1, shared by demCore's
    fitter (on coarse-grained DEM fields) and the continuum shear-band tools:

        eta* = K I^(alpha - 1)                                Eq. (flowbehavior)
        omega(r) = A + B erf((r - R_c) / W)                   Eq. (fit)
            omega = u_phi / (2 pi r Omega), Omega in rev/s
                                        (normalisedAngularVelocity)
        gammaDot_max = sqrt(pi) R_c Omega / W                 Eq. (s_r_max)
        W(z) = W_top [1 - (1 - z/H)^2]^beta                   Eq. (width2)

    Eq. (s_r_max) is the paper's first-order form with A = B = 1/2 and
    Omega in rev/s (the same Omega that normalises omega(r)); with the
    paper's half-rate gammaDot (shearRate.H) the exact centre value of the
    erf profile is 2 sqrt(pi) B R_c Omega / W, which it equals for B = 1/2.
    shearBandCentreShearRate() gives that exact value for any B.

\*---------------------------------------------------------------------------*/

#ifndef granularRheologyFlowAnalysis_H
#define granularRheologyFlowAnalysis_H

#include "dimensionlessNumbers.H"
#include "shearRate.H"

#include <cmath>

namespace granular
{
namespace rheology
{

//- eta* = K I^(alpha - 1), Eq. (flowbehavior)
inline double powerLawViscosity(double I, double K, double alpha)
{
    return K*std::pow(I, alpha - 1.0);
}

//- omega(r) = A + B erf((r - R_c)/W), Eq. (fit); W > 0
inline double shearBandProfile
(
    double r,
    double A,
    double B,
    double Rc,
    double W
)
{
    return A + B*std::erf((r - Rc)/W);
}

//- The normalised angular velocity of Eq. (fit), omega = u_phi/(2 pi r Omega),
//  from the angular velocity u_phi/r [rad/s] and the driving walls' rate
//  Omega [rev/s]: 0 on the still walls, 1 on the turning ones. The one
//  definition for the DEM (demCore's fit and shear-band analysis) and the
//  continuum (shearBandProfile)
inline double normalisedAngularVelocity
(
    double angularVelocity,
    double OmegaRevPerSecond
)
{
    return angularVelocity/(2*pi*OmegaRevPerSecond);
}

//- gammaDot_max = sqrt(pi) R_c Omega / W, Eq. (s_r_max); Omega [rev/s]
inline ShearRate shearBandMaximumShearRate
(
    double Rc,
    double W,
    double OmegaRevPerSecond
)
{
    return ShearRate::fromPaperDefinition
    (
        std::sqrt(pi)*Rc*OmegaRevPerSecond/W
    );
}

//- The exact paper-definition shear rate at r = R_c of the erf profile,
//  1/2 r d(u_phi/r)/dr = 2 sqrt(pi) B R_c Omega / W (Omega [rev/s])
inline ShearRate shearBandCentreShearRate
(
    double B,
    double Rc,
    double W,
    double OmegaRevPerSecond
)
{
    return ShearRate::fromPaperDefinition
    (
        2.0*std::sqrt(pi)*B*Rc*OmegaRevPerSecond/W
    );
}

//- W(z) = W_top [1 - (1 - z/H)^2]^beta, Eq. (width2); 0 <= z <= H
inline double shearBandWidth(double z, double Wtop, double H, double beta)
{
    const double s = 1.0 - z/H;
    const double base = 1.0 - s*s;
    return Wtop*std::pow(base > 0 ? base : 0.0, beta);
}

} // End namespace rheology
} // End namespace granular

#endif
