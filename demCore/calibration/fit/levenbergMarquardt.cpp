#include "fit/levenbergMarquardt.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace demcore
{
namespace calibration
{

namespace
{

Eigen::VectorXd clip(const LmProblem& pb, Eigen::VectorXd p)
{
    for (Eigen::Index k = 0; k < p.size(); ++k)
    {
        if (pb.lower.size() == p.size()) p(k) = std::max(p(k), pb.lower(k));
        if (pb.upper.size() == p.size()) p(k) = std::min(p(k), pb.upper(k));
    }
    return p;
}

double chi2Of(const LmProblem& pb, const Eigen::VectorXd& p,
              Eigen::VectorXd& r)
{
    r.resize(static_cast<Eigen::Index>(pb.nPoints));
    pb.residuals(p, r);
    const double c = r.squaredNorm();
    return std::isfinite(c) ? c : std::numeric_limits<double>::infinity();
}

Eigen::MatrixXd jacobian(const LmProblem& pb, const Eigen::VectorXd& p,
                         double relStep)
{
    const Eigen::Index m = p.size();
    const Eigen::Index n = static_cast<Eigen::Index>(pb.nPoints);
    Eigen::MatrixXd J(n, m);
    Eigen::VectorXd rp(n), rm(n);
    for (Eigen::Index k = 0; k < m; ++k)
    {
        const double h = relStep*std::max(std::abs(p(k)), 1e-12);
        Eigen::VectorXd pp = p, pm = p;
        pp(k) += h;
        pm(k) -= h;
        // one-sided at a bound
        double hp = h, hm = h;
        if (pb.upper.size() == m && pp(k) > pb.upper(k))
        {
            pp(k) = p(k);
            hp = 0;
        }
        if (pb.lower.size() == m && pm(k) < pb.lower(k))
        {
            pm(k) = p(k);
            hm = 0;
        }
        pb.residuals(pp, rp);
        pb.residuals(pm, rm);
        J.col(k) = (rp - rm)/(hp + hm);
    }
    return J;
}

} // namespace


LmResult levenbergMarquardt
(
    const LmProblem& pb,
    const Eigen::VectorXd& start,
    const LmOptions& opt
)
{
    const Eigen::Index m = start.size();
    if (pb.nPoints <= static_cast<std::size_t>(m))
    {
        std::ostringstream os;
        os << "least squares needs more points than parameters: "
           << pb.nPoints << " point(s) for " << m << " parameter(s)";
        throw std::invalid_argument(os.str());
    }
    LmResult res;
    res.nPoints = pb.nPoints;
    Eigen::VectorXd p = clip(pb, start);
    Eigen::VectorXd r;
    double chi2 = chi2Of(pb, p, r);
    if (!std::isfinite(chi2))
    {
        res.params = p;
        res.message = "the model is not finite at the starting point";
        return res;
    }
    double lambda = 1e-3;
    for (res.iterations = 0; res.iterations < opt.maxIterations;
         ++res.iterations)
    {
        const Eigen::MatrixXd J = jacobian(pb, p, opt.relativeStep);
        const Eigen::MatrixXd A = J.transpose()*J;
        const Eigen::VectorXd g = J.transpose()*r;
        Eigen::VectorXd d = A.diagonal();
        for (Eigen::Index k = 0; k < m; ++k)
        {
            if (!(d(k) > 0)) d(k) = 1e-30;
        }
        bool improved = false;
        double stepNorm = 0;
        for (int tries = 0; tries < 40; ++tries)
        {
            Eigen::MatrixXd Ad = A;
            Ad.diagonal() += lambda*d;
            const Eigen::VectorXd dp = Ad.ldlt().solve(-g);
            const Eigen::VectorXd pt = clip(pb, p + dp);
            Eigen::VectorXd rt;
            const double ct = chi2Of(pb, pt, rt);
            if (ct < chi2)
            {
                stepNorm = ((pt - p).array()
                          /(p.array().abs() + 1e-30)).matrix().norm();
                const double drop = (chi2 - ct)/std::max(chi2, 1e-300);
                p = pt;
                r = rt;
                chi2 = ct;
                lambda = std::max(lambda/10, 1e-12);
                improved = true;
                if (drop < opt.relativeTolerance
                 || stepNorm < opt.relativeTolerance)
                {
                    res.converged = true;
                }
                break;
            }
            lambda *= 10;
        }
        if (!improved)
        {
            // no descent possible: at the minimum to within round-off
            res.converged = true;
        }
        if (res.converged)
        {
            break;
        }
    }
    res.params = p;
    res.chi2 = chi2;
    const double dof = double(pb.nPoints) - double(m);
    res.residualVariance = chi2/dof;

    // covariance s^2 (J^T J)^-1 in the scaled basis, by SVD
    const Eigen::MatrixXd J = jacobian(pb, p, opt.relativeStep);
    Eigen::VectorXd scale(m);
    for (Eigen::Index k = 0; k < m; ++k)
    {
        const double c = J.col(k).norm();
        scale(k) = c > 0 ? 1/c : 1;
    }
    const Eigen::MatrixXd Js = J*scale.asDiagonal();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Js, Eigen::ComputeThinV);
    const Eigen::VectorXd sv = svd.singularValues();
    const double smax = sv.size() ? sv(0) : 0;
    const double smin = sv.size() ? sv(sv.size() - 1) : 0;
    res.covarianceOk = smin > 0 && (smax*smax)/(smin*smin) < opt.conditionLimit;
    Eigen::VectorXd inv2(sv.size());
    for (Eigen::Index k = 0; k < sv.size(); ++k)
    {
        inv2(k) = sv(k) > smax*1e-12 ? 1/(sv(k)*sv(k)) : 0;
    }
    const Eigen::MatrixXd V = svd.matrixV();
    const Eigen::MatrixXd covS = V*inv2.asDiagonal()*V.transpose();
    res.covariance = res.residualVariance
                   *(scale.asDiagonal()*covS*scale.asDiagonal());
    res.standardErrors = res.covariance.diagonal().cwiseSqrt();
    if (!res.covarianceOk)
    {
        res.standardErrors.setConstant
        (
            std::numeric_limits<double>::infinity()
        );
        res.message = "the parameters are not all determined by the data "
                      "(singular or ill-conditioned normal matrix)";
    }
    else if (!res.converged)
    {
        res.message = "no convergence within the iteration limit";
    }
    return res;
}


std::string undeterminedParameters
(
    const LmResult& f,
    const LmProblem& pb,
    const std::vector<std::string>& names,
    double maxRelativeError
)
{
    if (!f.covarianceOk)
    {
        return "undetermined (singular covariance)";
    }
    auto str = [](double v)
    {
        std::ostringstream os;
        os.precision(4);
        os << v;
        return os.str();
    };
    for (Eigen::Index k = 0; k < f.params.size(); ++k)
    {
        const double v = f.params(k), se = f.standardErrors(k);
        const std::string& name = names.at(static_cast<std::size_t>(k));
        if (!(se <= maxRelativeError*std::abs(v)))
        {
            return name + " = " + str(v) + " +- " + str(se)
                 + " (relative error above " + str(maxRelativeError) + ")";
        }
        if ((pb.lower.size() == f.params.size()
             && v <= pb.lower(k)*(1 + 1e-9) + 1e-300)
         || (pb.upper.size() == f.params.size()
             && v >= pb.upper(k)*(1 - 1e-9)))
        {
            return name + " at its search bound " + str(v);
        }
    }
    return std::string();
}

} // namespace calibration
} // namespace demcore
