// demCore calibration: the joint fit and the error bars that hold
// (issue 13, items 1, 2 and 4).
//
// Why. A coarse-grained run is a few thousand cells, but neighbouring cells
// share particles through the kernel (a Gaussian of width w correlates a
// field over an area of about 4 pi w^2, several cells) and successive
// snapshots share contact networks. Least-squares errors that take every
// cell as an independent point are too small by the square root of the
// number of correlated points: coefficients of independent realizations
// differed by 5 to 20 of them.
//
// 1. Decorrelation. Each run keeps its sums per time slice (CgTimeSlices);
//    the fields of single slices give the integrated autocorrelation time
//    tau_int of mu and of the shear rate over the critical-state cells
//    (timeSeries.hpp), printed per run.
// 2. Block bootstrap. A resample of a run takes its slices in circular
//    moving blocks of L = ceil(3 tau_int) slices (at least 1, at most half
//    the slices) and coarse-grains them as one run (resampleInTime: ratios
//    of the resampled sums, band flags re-derived), each run independently.
//    CHOICE: whole fields are resampled, so the kernel's correlation
//    between neighbouring cells is carried by every resample; no thinning
//    or effective number of points is needed (the kernel's correlation area
//    in cells is printed for scale only). Every resample is refitted by
//    the protocol's own fit (the sequential stages, or the paper's steps)
//    with the keys the full fit chose (FitSettings::forcedStageKeys), then
//    the joint fit. The spread of the
//    coefficients over the resamples is their standard error; their sample
//    covariance and correlation matrix are reported.
// 3. Joint fit. After the sequential stages, every fitted coefficient is
//    refined at once on the union of the stages' points (band centre of
//    all runs, critical state of the dry runs with p* > pStarCreepMin),
//    least squares on (mu - mu_model(I, p*, pg*, Bo))/sigma_mu, the model
//    the core's frictionCoefficient with every correction on, sigma_mu
//    each cell's bootstrap standard deviation of mu (cells without one are
//    left out; no bootstrap: unweighted). Coefficients that no stage
//    fitted stay fixed at their start values.
// 4. Stable quantities. mu_I, f_g, f_c, f_q at fixed arguments inside each
//    stage's data range, with bootstrap errors, and 16-84 % bands of the
//    curves.
// 5. Replicas. Runs repeated from independent packings (campaign key
//    replicas) are pooled in the fit; addReplicaSpread() puts the spread
//    of separate fits of each replica next to the bootstrap error and
//    reports the larger.
#pragma once

#include "cg/coarseGraining.hpp"
#include "fit/rheologyFit.hpp"

#include <functional>
#include <string>
#include <vector>

namespace demcore
{
namespace calibration
{

//- sigma_mu of a point (run, cell); NaN: unknown
using PointSigma = std::function<double(const FitPoint&)>;

//- The joint fit on rep.points, starting at rep.coefficients, refining
//  `keys` (empty: every coefficient rep.estimates marks fitted). With
//  `forced` the result is taken as it is (a bootstrap resample); else it
//  is kept only when converged, with a regular covariance, inside the
//  bounds and validate(). Updates rep.coefficients, rep.estimates (value,
//  naive error, stage "joint/<stage>"), rep.joint and rep.protocol
void refineJointly
(
    FitReport& rep,
    const FitSettings& settings,
    const PointSigma& sigma,
    const std::vector<std::string>& keys = std::vector<std::string>(),
    bool forced = false
);

//- Decorrelation times, the joint fit (weighted by the bootstrap's
//  sigma_mu) and the bootstrap errors of rep, the fit refit(runs) of the
//  data; every resample is refitted with refit (observe sees each one);
//  runs without time slices get the naive errors and a message saying so
void estimateUncertainty
(
    const std::vector<CgResult>& runs,
    const FitSettings& settings,
    FitReport& rep,
    const ProtocolFit& refit,
    const ResampleObserver& observe = ResampleObserver()
);

//- The spread of independent realizations: perReplica are fits of each
//  replica's runs alone; for every coefficient fitted in all of them,
//  stdErrorReplicas = their standard deviation / sqrt(N) and the reported
//  stdError the larger of it and the bootstrap's
void addReplicaSpread
(
    FitReport& pooled,
    const std::vector<FitReport>& perReplica
);

//- The paper's appendix errors (0 where the paper gives none)
double paperStandardError(const std::string& key);

} // namespace calibration
} // namespace demcore
