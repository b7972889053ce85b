#pragma once
// The damped Gauss-Newton (Levenberg-Marquardt) refinement the fits share: from a start that
// an algebraic fit gives, it minimises the sum of squared residuals. Internal to the fits.

#include <Eigen/Dense>

#include <algorithm>
#include <cstddef>

namespace diddy::calibration::detail {

// `residuals(params, r, J)` fills the residuals r (one per sample) and their Jacobian J at
// params and returns false where params make no sense (a negative radius). Returns the best
// params found, never worse than the start.
template <int N, class Residuals>
Eigen::Matrix<double, N, 1> refine(Eigen::Matrix<double, N, 1> params, std::size_t samples, Residuals residuals) {
    using Vector = Eigen::Matrix<double, N, 1>;
    using Square = Eigen::Matrix<double, N, N>;
    Eigen::VectorXd r(samples);
    Eigen::MatrixXd jacobian(samples, N);
    if (!residuals(params, r, jacobian)) return params;
    double cost = r.squaredNorm();
    double damping = 1e-3;
    for (int iteration = 0; iteration < 100 && damping < 1e12; ++iteration) {
        const Square normal = jacobian.transpose() * jacobian;
        const Vector gradient = jacobian.transpose() * r;
        Square damped = normal;
        damped.diagonal() += damping * normal.diagonal().cwiseMax(1e-12);
        const Vector step = damped.ldlt().solve(-gradient);
        const Vector candidate = params + step;
        Eigen::VectorXd candidate_r(samples);
        Eigen::MatrixXd candidate_jacobian(samples, N);
        if (!step.allFinite() || !residuals(candidate, candidate_r, candidate_jacobian) ||
            candidate_r.squaredNorm() >= cost) {
            damping *= 10.0;
            continue;
        }
        const bool converged = step.norm() <= 1e-12 * (1.0 + params.norm());
        params = candidate;
        r = candidate_r;
        jacobian = candidate_jacobian;
        cost = r.squaredNorm();
        damping = std::max(damping / 10.0, 1e-12);
        if (converged) break;
    }
    return params;
}

}  // namespace diddy::calibration::detail
