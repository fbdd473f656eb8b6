#include "cg/cgKernel.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace demcore
{
namespace calibration
{

namespace
{
constexpr double pi = 3.14159265358979323846;
}

KernelType kernelTypeFromName(const std::string& name)
{
    if (name == "gaussian")
    {
        return KernelType::gaussian;
    }
    if (name == "lucy")
    {
        return KernelType::lucy;
    }
    throw std::invalid_argument
    (
        "kernel = '" + name + "' is not known: allowed gaussian, lucy"
    );
}

std::string kernelTypeName(KernelType t)
{
    return t == KernelType::gaussian ? "gaussian" : "lucy";
}

CgKernel::CgKernel(KernelType type, double width, double cutoff)
:
    type_(type),
    width_(width),
    cutoff_(cutoff),
    norm_(0)
{
    std::ostringstream os;
    if (!(width > 0) || !std::isfinite(width))
    {
        os << "kernel width = " << width << " is out of range: allowed > 0";
        throw std::invalid_argument(os.str());
    }
    if (!(cutoff > 0) || !std::isfinite(cutoff)
     || (type == KernelType::gaussian && cutoff < width))
    {
        os << "kernel cutoff = " << cutoff << " is out of range: allowed >= "
           << "width (" << width << ")";
        throw std::invalid_argument(os.str());
    }
    if (type == KernelType::gaussian)
    {
        const double ec = std::exp(-cutoff*cutoff/(2*width*width));
        norm_ = 1.0/(2*pi*width*width*(1 - ec));
    }
    else
    {
        norm_ = 5.0/(pi*cutoff*cutoff);
    }
}

double CgKernel::value(double dr, double dz) const
{
    const double rho2 = dr*dr + dz*dz;
    if (rho2 >= cutoff_*cutoff_)
    {
        return 0;
    }
    if (type_ == KernelType::gaussian)
    {
        return norm_*std::exp(-rho2/(2*width_*width_));
    }
    const double q = std::sqrt(rho2)/cutoff_;
    const double omq = 1 - q;
    return norm_*(1 + 3*q)*omq*omq*omq;
}

void CgKernel::valueAndGradient
(
    double dr,
    double dz,
    double& psi,
    double& dPsiDr,
    double& dPsiDz
) const
{
    const double rho2 = dr*dr + dz*dz;
    if (rho2 >= cutoff_*cutoff_)
    {
        psi = dPsiDr = dPsiDz = 0;
        return;
    }
    if (type_ == KernelType::gaussian)
    {
        psi = norm_*std::exp(-rho2/(2*width_*width_));
        const double f = -psi/(width_*width_);
        dPsiDr = f*dr;
        dPsiDz = f*dz;
        return;
    }
    const double q = std::sqrt(rho2)/cutoff_;
    const double omq = 1 - q;
    psi = norm_*(1 + 3*q)*omq*omq*omq;
    // d psi / d rho = -12 norm q (1 - q)^2 / c; grad = (d psi/d rho) rho_vec/rho
    const double f = -12*norm_*omq*omq/(cutoff_*cutoff_);
    dPsiDr = f*dr;
    dPsiDz = f*dz;
}

} // namespace calibration
} // namespace demcore
