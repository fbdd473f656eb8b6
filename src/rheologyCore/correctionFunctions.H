/*---------------------------------------------------------------------------*\
    rheologyCore: the generalized granular rheology of Roy, Luding & Weinhart,
    New J. Phys. 19 (2017) 043014. Header-only, plain C++14.
-------------------------------------------------------------------------------
Description
    The five factors of Eq. (comprheo), one function each, functions of the
    dimensionless numbers only:

        mu_I(I)   = mu_o + (mu_inf - mu_o) / (1 + I_o/I)      Eq. (mu(I))
        f_p(p*)   = 1 - (p* / p_o*)^beta                      Eq. (mu(I,P))
        f_g(pg*)  = 1 - a' exp(-pg* / pg_o*)                  Eq. (eq:smallp)
        f_q(I)    = 1 - exp(-(I/I*)^alpha_1)                  Eq. (mu(I,P)_small)
        f_c(Bo)   = 1 + a Bo                                  Eq. (mu)

    Limits, as implemented:
      - mu_I(0) = mu_o and mu_I(inf) = mu_inf (written as I/(I + I_o),
        which is the same function and finite at both ends).
      - f_p: the model ends where f_p reaches 0, at p* = p_o*. CHOICE: for
        p* > p_o* (or p* < 0) softnessCorrection() throws
        std::domain_error with the value and the range; it never returns a
        zero or negative friction silently.
      - f_q(0) = 0: static material has no friction in the creep model; the
        viscosity is then regularised by the caller (see generalizedMuI.H).

\*---------------------------------------------------------------------------*/

#ifndef granularRheologyCorrectionFunctions_H
#define granularRheologyCorrectionFunctions_H

#include "coefficients.H"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace granular
{
namespace rheology
{

//- mu_I(I), Eq. (mu(I)); I >= 0, I = +inf gives mu_inf
inline double inertialFriction(double I, const Coefficients& c)
{
    if (std::isinf(I))
    {
        return c.mu_inf;
    }
    return c.mu_o + (c.mu_inf - c.mu_o)*I/(I + c.I_o);
}

//- True where f_p(p*) is inside the model's range, 0 <= p* <= p_o*
inline bool softnessInRange(double pStar, const Coefficients& c)
{
    return pStar >= 0 && pStar <= c.pStar_o;
}

//- f_p(p*), Eq. (mu(I,P)); throws std::domain_error outside 0 <= p* <= p_o*
inline double softnessCorrection(double pStar, const Coefficients& c)
{
    if (!softnessInRange(pStar, c))
    {
        std::ostringstream os;
        os.precision(8);
        os  << "softness correction f_p(p*) outside its range: p* = "
            << pStar << ", allowed 0 <= p* <= pStar_o = " << c.pStar_o
            << " (f_p <= 0 there: particles too soft for this pressure)";
        throw std::domain_error(os.str());
    }
    return 1.0 - std::pow(pStar/c.pStar_o, c.beta);
}

//- f_g(pg*), Eq. (eq:smallp); f_g(0) = 1 - a', f_g(inf) = 1
inline double smallPressureCorrection(double pgStar, const Coefficients& c)
{
    return 1.0 - c.aPrime*std::exp(-pgStar/c.pgStar_o);
}

//- f_q(I), Eq. (mu(I,P)_small); f_q(0) = 0, f_q(I*) = 1 - 1/e, f_q(inf) = 1
inline double creepCorrection(double I, const Coefficients& c)
{
    if (std::isinf(I))
    {
        return 1.0;
    }
    return 1.0 - std::exp(-std::pow(I/c.IStar, c.alpha_1));
}

//- f_c(Bo), Eq. (mu); Bo >= 0
inline double cohesionCorrection(double Bo, const Coefficients& c)
{
    return 1.0 + c.a*Bo;
}

} // End namespace rheology
} // End namespace granular

#endif
