/*---------------------------------------------------------------------------*\
    rheologyCore: the generalized granular rheology of Roy, Luding & Weinhart,
    New J. Phys. 19 (2017) 043014. Header-only, plain C++14.
-------------------------------------------------------------------------------
Class
    granular::rheology::ShearRate

Description
    The shear rate in the PAPER's definition, Eq. (s_r):

        gammaDot = 1/2 sqrt( (du_phi/dr - u_phi/r)^2 + (du_phi/dz)^2 )
                 = sqrt(D_rphi^2 + D_zphi^2),        D = sym(grad u)

    It is HALF the engineering shear rate: in simple shear u_x(y),
    gammaDot = 1/2 du_x/dy. The fitted I_o and I* refer to it.

    OpenFOAM's viscosityModel::strainRate() is sqrt(2)|sym(grad U)|, which
    equals du_x/dy in simple shear, i.e. TWICE the paper's value.

    A bare double is never accepted where the paper's gammaDot is meant:
    every function of this core takes a ShearRate, and a ShearRate is made
    only through a named constructor that says which convention its argument
    follows. Passing strainRate() by mistake is then a compile error.

\*---------------------------------------------------------------------------*/

#ifndef granularRheologyShearRate_H
#define granularRheologyShearRate_H

namespace granular
{
namespace rheology
{

class ShearRate
{
    double paper_;

    explicit constexpr ShearRate(double paperValue) : paper_(paperValue) {}

public:

    //- From the paper's gammaDot (Eq. s_r) [1/s]
    static constexpr ShearRate fromPaperDefinition(double gammaDotPaper)
    {
        return ShearRate(gammaDotPaper);
    }

    //- From OpenFOAM's strainRate() = sqrt(2)|sym(grad U)| [1/s]
    static constexpr ShearRate fromOpenFOAMStrainRate(double strainRate)
    {
        return ShearRate(0.5*strainRate);
    }

    //- From the engineering shear rate du_x/dy of a simple shear [1/s]
    static constexpr ShearRate fromEngineeringShearRate(double dudy)
    {
        return ShearRate(0.5*dudy);
    }

    //- From the magnitude of the strain-rate tensor, |D| = sqrt(D:D)
    //  (for a pure shear |D| = sqrt(2) gammaDot_paper)
    static ShearRate fromStrainRateTensorNorm(double normD);

    //- The paper's gammaDot [1/s]
    constexpr double paper() const { return paper_; }

    //- The value OpenFOAM's strainRate() would return [1/s]
    constexpr double openFOAMStrainRate() const { return 2.0*paper_; }
};

inline ShearRate ShearRate::fromStrainRateTensorNorm(double normD)
{
    // |D|^2 = 2 (D_rphi^2 + D_zphi^2) for a pure shear
    return ShearRate(normD/1.4142135623730951);
}

} // End namespace rheology
} // End namespace granular

#endif
