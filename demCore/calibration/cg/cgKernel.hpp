// demCore calibration: the coarse-graining kernels in the (r, z) plane.
//
// Both are normalised in the plane, int psi(dr, dz) d(dr) d(dz) = 1, and
// vanish beyond the cut-off c (rho = sqrt(dr^2 + dz^2)):
//
//   Gaussian (width w):  psi = exp(-rho^2 / (2 w^2)) / (2 pi w^2 (1 - e_c)),
//                        e_c = exp(-c^2 / (2 w^2))   (renormalised truncation)
//   Lucy (cut-off c):    psi = 5 / (pi c^2) (1 + 3q)(1 - q)^3,  q = rho / c
//                        (Lucy 1977 in two dimensions; its only length is c)
//
// CHOICE: the issue asks for a configurable width with a default of about a
// particle radius; the width w is the Gaussian's standard deviation, the
// cut-off c defaults to 3 w for both kernels (for Lucy c alone sets the shape;
// its rms radius is 0.42 c = 1.27 w per direction for c = 3 w).
//
// The toroidal (axisymmetric) coarse-graining of coarseGraining.hpp divides
// this planar kernel by (Phi r_i), Phi the wedge angle, r_i the radius of the
// source point: see there.
#pragma once

#include <string>

namespace demcore
{
namespace calibration
{

enum class KernelType
{
    gaussian,
    lucy
};

//- "gaussian" or "lucy" (throws std::invalid_argument naming the value)
KernelType kernelTypeFromName(const std::string& name);
std::string kernelTypeName(KernelType t);

class CgKernel
{
    KernelType type_;
    double width_;
    double cutoff_;
    double norm_;

public:
    //- Throws std::invalid_argument for width <= 0 or cutoff <= 0 (Gaussian:
    //  cutoff must be >= width)
    CgKernel(KernelType type, double width, double cutoff);

    KernelType type() const { return type_; }
    double width() const { return width_; }
    double cutoff() const { return cutoff_; }

    //- psi(dr, dz), dr = r - r_source, dz = z - z_source
    double value(double dr, double dz) const;

    //- psi and its gradient with respect to the field point (r, z)
    void valueAndGradient
    (
        double dr,
        double dz,
        double& psi,
        double& dPsiDr,
        double& dPsiDz
    ) const;
};

} // namespace calibration
} // namespace demcore
