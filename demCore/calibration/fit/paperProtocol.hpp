// demCore calibration: the paper's own fitting protocol (Roy, Luding &
// Weinhart 2017, Sec. 4 and 5), `demCore fit --protocol paper` or
// `[fit] protocol = "paper"` in a campaign; the default protocol,
// "sequential", is fitRheology (rheologyFit.hpp). One pass, in the paper's
// order, on the same FitPoint data (fitPoints(runs)), every formula from the
// rheology core, every step a Levenberg-Marquardt fit (runFitStage):
//
//   1. mu_I (mu_o, mu_inf, I_o), Eq. (mu(I)), Fig. local: dry runs, band
//      centre, bulk (pg* >= pgStarBulk: f_g ~ 1, Sec. 4.3), data
//      mu / f_p(p*) against I with f_p at the start (paper) beta, pStar_o;
//      when the data reach p* >= softnessSpan pStar_o, mu against
//      mu_I(I) f_p(p*) with beta, pStar_o fitted too (as fitRheology).
//   2. f_c (a), Eq. (mu), Fig. mu_lim: the RAW friction of the wet band
//      centre against the local Bo, mu = mu_o f_c(Bo) (data mu / mu_o), bulk
//      (pg* >= pgStarBulk), mu_o of step 1 (CHOICE in paperProtocol.cpp).
//   3. f_g (aPrime, pgStar_o), Eq. (eq:smallp), Fig. smallprcoh: band centre
//      of the dry AND wet runs, every pg*, data mu / (mu_I f_p f_c) against
//      pg* (the appendix's 0.75 / 2.30, not the dry-only 0.71 / 2.56).
//   4. f_q (alpha_1, I*), Eq. (mu(I,P)_small), Fig. nonlocal: dry runs,
//      critical state (gammaDot > 0.1 gammaDot_max), p* > pStarCreepMin,
//      data mu / (mu_I f_p f_g) against I; one I* per rotation rate Omega,
//      alpha_1 shared (one joint fit); then I* = c Omega^s and the linear
//      I* = b Omega ("I* scales linearly with the external shear rate").
//
// The paper neglects f_g (pg* >= 10), f_q (band centre) and, in step 2,
// mu_I(I)/mu_o and f_p: the protocol keeps those neglects (that is the
// protocol); fitRheology's later passes remove them. Errors: the block
// bootstrap of uncertainty.hpp, every resample refitted through the four
// steps (so a step's error carries the earlier steps'); each step's own
// least-squares error, conditional on the earlier steps, is the "naive"
// column.
#pragma once

#include "fit/rheologyFit.hpp"

#include <ostream>
#include <string>
#include <vector>

namespace demcore
{

class H5File;   // demcore/io/Hdf5File.hpp

namespace calibration
{

//- The protocols of demCore fit, the default first: sequential, paper
const std::vector<std::string>& fitProtocols();

//- Empty when name is a protocol, else "'NAME' is not a fit protocol:
//  allowed sequential, paper" (callers prefix the option or key)
std::string checkFitProtocol(const std::string& name);

//- One line on what a protocol does (dictionary and summary)
std::string protocolDescription(const std::string& name);

//- The fit of settings.protocol: fitRheology or fitPaperProtocol; throws
//  std::invalid_argument naming the protocol and the allowed ones
FitReport fitWithProtocol
(
    const std::vector<CgResult>& runs,
    const FitSettings& settings
);

//- The paper's four steps once, naive errors (the ProtocolFit of the
//  paper protocol: the data's fit and every bootstrap resample's)
FitReport fitPaperProtocolOnce
(
    const std::vector<CgResult>& runs,
    const FitSettings& settings
);

//- The paper's protocol with the errors that hold: fitWithErrors with
//  fitPaperProtocolOnce (block bootstrap of settings.resamples resamples,
//  no joint fit), the per-rate I* and their scaling with the bootstrap
//  errors too; the shear-band analysis with the protocol's coefficients
FitReport fitPaperProtocol
(
    const std::vector<CgResult>& runs,
    const FitSettings& settings = FitSettings()
);

//- Step 4's last part: I* = c Omega^s (3 rates at least) and I* = b Omega
//  (2 at least) fitted to the fitted rates with Omega > 0
RateScalingFit fitRateScaling(const std::vector<RateCreepFit>& perRate);

//- The paper's appendix uncertainty of coefficient key k (0: none given)
double paperStandardError(std::size_t k);

//- The per-rate I* table, the scaling, and the table "paper protocol vs
//  the paper's appendix table" (printFitSummary calls it for "paper")
void printPaperProtocol(std::ostream& os, const FitReport& report);

//- /creepPerRate of fit.h5 (nothing when the report has no per-rate fit)
void writeCreepPerRateH5(H5File& file, const FitReport& report);

//- creepPerRate.csv and IStarScaling.csv in folder (same condition)
void writeCreepPerRateCsv(const FitReport& report, const std::string& folder);

} // namespace calibration
} // namespace demcore
