// demCore calibration: Levenberg-Marquardt nonlinear least squares with
// standard errors from the covariance (Eigen).
//
// Minimises chi2(p) = sum_i r_i(p)^2 over p within optional box bounds.
// Marquardt's scaled damping: (J^T J + lambda diag(J^T J)) dp = -J^T r, the
// Jacobian by central differences with steps relative to |p_k|. At the
// minimum the covariance is s^2 (J^T J)^-1, s^2 = chi2 / (n - m), computed
// through a pseudo-inverse so a rank-deficient problem is detected (then
// covarianceOk = false and the degenerate directions are named by the
// caller) instead of returning infinite or NaN errors silently.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace demcore
{
namespace calibration
{

struct LmProblem
{
    //- Residuals r(p) (size nPoints) for parameters p
    std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)> residuals;
    std::size_t nPoints = 0;
    Eigen::VectorXd lower;   //!< empty: unbounded
    Eigen::VectorXd upper;
};

struct LmOptions
{
    int maxIterations = 200;
    double relativeTolerance = 1e-10;  //!< on chi2 and on the step
    double relativeStep = 1e-6;        //!< finite-difference step
    double conditionLimit = 1e12;      //!< of J^T J in the scaled basis
};

struct LmResult
{
    Eigen::VectorXd params;
    Eigen::VectorXd standardErrors;
    Eigen::MatrixXd covariance;
    double chi2 = 0;
    double residualVariance = 0;     //!< s^2
    std::size_t nPoints = 0;
    int iterations = 0;
    bool converged = false;
    bool covarianceOk = false;
    std::string message;
};

//- Throws std::invalid_argument when nPoints <= number of parameters
LmResult levenbergMarquardt
(
    const LmProblem& problem,
    const Eigen::VectorXd& start,
    const LmOptions& options = LmOptions()
);

//- Why a fit does not determine its parameters, empty when it does: a
//  singular covariance, a standard error above maxRelativeError times its
//  value ("NAME = V +- SE (relative error above X)"), or a value at its
//  search bound ("NAME at its search bound V"); names[k] names parameter k
std::string undeterminedParameters
(
    const LmResult& fit,
    const LmProblem& problem,
    const std::vector<std::string>& names,
    double maxRelativeError
);

} // namespace calibration
} // namespace demcore
