// demCore calibration: the paper's Sec. 6.1 shear-band analysis of one
// coarse-grained run.
//
// Per height z (grid rows inside the analysis region): fit of
//     omega(r) = u_phi / (2 pi r Omega) = A + B erf((r - R_c) / W)
// (Eq. (fit), rheologyCore flowAnalysis.H) to the coarse-grained angular
// velocity over the analysis r-range; then the width law
//     W(z) = W_top [1 - (1 - z/H)^2]^beta                     Eq. (width2)
// with H the fill height, and per row the predicted band-centre values
//     gammaDot_max = sqrt(pi) R_c Omega / W                   Eq. (s_r_max)
//     I_max = gammaDot_max d / sqrt(p/rho),  p = rho_b g (H - z)   Eq. (Imax)
//     eta*_max = eta*(gammaDot_max, p) of the generalized rheology
// CHOICES: rho_b is the run's measured mean bulk density (the paper assumes
// 0.6 rho_p); eta*_max uses f_g, f_c, f_p and mu_I (f_q off, as the paper
// neglects it at the band centre); H comes from the run's parameters, else
// from the height where the r-averaged solid fraction falls to half its
// bulk value.
#pragma once

#include "cg/coarseGraining.hpp"

#include <ostream>
#include <string>
#include <vector>

namespace demcore
{
namespace calibration
{

struct ShearBandRow
{
    double z = 0;
    double A = 0, B = 0, Rc = 0, W = 0;
    double seA = 0, seB = 0, seRc = 0, seW = 0;
    std::size_t nPoints = 0;
    double gammaDotMaxPredicted = 0;  //!< Eq. (s_r_max)
    double gammaDotMaxCg = 0;         //!< max of the coarse-grained row
    double pHydrostatic = 0;
    double IMax = 0;
    double etaStarMax = 0;
};

struct ShearBandAnalysis
{
    std::vector<ShearBandRow> rows;  //!< rows whose erf fit succeeded
    double fillHeight = 0;
    double bulkDensity = 0;
    bool widthFitted = false;
    double Wtop = 0, seWtop = 0, beta = 0, seBeta = 0;
    std::size_t nWidthPoints = 0;
    std::string message;             //!< what could not be done, and why
};

//- One erf fit omega(r) = A + B erf((r - R_c)/W), Eq. (fit), of one height
struct ErfProfileFit
{
    bool ok = false;
    double A = 0, B = 0, Rc = 0, W = 0;
    double seA = 0, seB = 0, seRc = 0, seW = 0;
    std::size_t nPoints = 0;
};

//- Fit of the points (r sorted ascending, at least 6); ok only when the
//  covariance is determined and the band lies inside the points (R_c
//  between the first and last r, W below their span)
ErfProfileFit fitErfProfile
(
    const std::vector<double>& r,
    const std::vector<double>& omega
);

//- The row of height z with the erf fit's values (predictions left 0)
ShearBandRow shearBandRow(double z, const ErfProfileFit& f);

//- W(z) = W_top [1 - (1 - z/H)^2]^beta, Eq. (width2), fitted to the rows'
//  widths (at least 4); fills widthFitted, Wtop, beta, their errors and
//  nWidthPoints of out, and appends what failed to msg
void fitWidthLaw(ShearBandAnalysis& out, std::ostream& msg);

//- The analysis with the given coefficients for eta*_max
ShearBandAnalysis analyseShearBand
(
    const CgResult& cg,
    const granular::rheology::Coefficients& coeffs
);

//- The analysis of a velocity profile given as points (r, z, omega), e.g. a
//  continuum's cells (io/profileTable.hpp): per height (z rounded to 1e-9 m)
//  the points inside exclR x exclZ (an empty range: all), sorted in r, one
//  erf fit each; then W(z) when fillHeight is given (not NaN), else a note
//  in the message. No predictions (no material)
ShearBandAnalysis analyseProfilePoints
(
    const std::vector<double>& r,
    const std::vector<double>& z,
    const std::vector<double>& omega,
    const std::vector<double>& exclR,
    const std::vector<double>& exclZ,
    double fillHeight
);

//- Fill height: the parameters' value, else estimated from solid fraction
double fillHeightOf(const CgResult& cg);

} // namespace calibration
} // namespace demcore
