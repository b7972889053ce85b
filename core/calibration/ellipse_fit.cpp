#include "ellipse_fit.hpp"

#include "gauss_newton.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace diddy::calibration {
namespace {

// A x^2 + B y^2 + C x + D y + E = 0 with A + B = 1 (which treats x and y alike) is linear
// in B, C, D, E. Returns centre x, y and semi-axes x, y.
std::optional<Eigen::Vector4d> algebraic_ellipse(std::span<const PlanePoint> points) {
    Eigen::MatrixXd design(points.size(), 4);
    Eigen::VectorXd target(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double x = points[i].x;
        const double y = points[i].y;
        design.row(i) << y * y - x * x, x, y, 1.0;
        target(i) = -x * x;
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> solver(design);
    if (solver.rank() < 4) return std::nullopt;
    const Eigen::Vector4d solution = solver.solve(target);
    const double b = solution(0);
    const double a = 1.0 - b;
    if (!(a > 0.0) || !(b > 0.0)) return std::nullopt;  // a hyperbola or a parabola: no ellipse
    const double centre_x = -solution(1) / (2.0 * a);
    const double centre_y = -solution(2) / (2.0 * b);
    // A (x - cx)^2 + B (y - cy)^2 = G
    const double g = a * centre_x * centre_x + b * centre_y * centre_y - solution(3);
    if (!(g > 0.0) || !std::isfinite(g)) return std::nullopt;
    return Eigen::Vector4d(centre_x, centre_y, std::sqrt(g / a), std::sqrt(g / b));
}

EllipseFit described(const Eigen::Vector4d& ellipse) {
    EllipseFit fit;
    fit.centre_x = ellipse(0);
    fit.centre_y = ellipse(1);
    fit.semi_axis_x = ellipse(2);
    fit.semi_axis_y = ellipse(3);
    fit.radius = std::sqrt(fit.semi_axis_x * fit.semi_axis_y);
    fit.scale_x = fit.radius / fit.semi_axis_x;
    fit.scale_y = fit.radius / fit.semi_axis_y;
    return fit;
}

}  // namespace

PlanePoint corrected(const EllipseFit& ellipse, PlanePoint point) {
    return {(point.x - ellipse.centre_x) * ellipse.scale_x, (point.y - ellipse.centre_y) * ellipse.scale_y};
}

std::optional<EllipseFit> fit_axis_aligned_ellipse(std::span<const PlanePoint> points) {
    if (points.size() < 5) return std::nullopt;
    const auto start = algebraic_ellipse(points);
    if (!start) return std::nullopt;
    // Residual: rho - 1, rho the point's distance from the centre in units of the semi-axes
    // (1 on the ellipse). Without units it weights both axes alike.
    auto residuals = [&](const Eigen::Vector4d& ellipse, Eigen::VectorXd& r, Eigen::MatrixXd& jacobian) {
        if (!(ellipse(2) > 0.0) || !(ellipse(3) > 0.0)) return false;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const double u = (points[i].x - ellipse(0)) / ellipse(2);
            const double v = (points[i].y - ellipse(1)) / ellipse(3);
            const double rho = std::hypot(u, v);
            if (rho == 0.0) return false;
            r(i) = rho - 1.0;
            jacobian.row(i) << -u / (ellipse(2) * rho), -v / (ellipse(3) * rho), -u * u / (ellipse(2) * rho),
                -v * v / (ellipse(3) * rho);
        }
        return true;
    };
    EllipseFit fit = described(detail::refine<4>(*start, points.size(), residuals));
    double sum_of_squares = 0.0;
    for (const auto& point : points) {
        const PlanePoint on_circle = corrected(fit, point);
        const double off = std::hypot(on_circle.x, on_circle.y) - fit.radius;
        sum_of_squares += off * off;
    }
    fit.rms = std::sqrt(sum_of_squares / points.size());
    return fit;
}

}  // namespace diddy::calibration
