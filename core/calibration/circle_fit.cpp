#include "circle_fit.hpp"

#include "gauss_newton.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace diddy::calibration {
namespace {

// x^2 + y^2 + D x + E y + F = 0 is linear in D, E, F: one least-squares solve. It weights
// points by their distance from the centre, so on an arc it comes out a little small:
// good enough as a start.
std::optional<Eigen::Vector3d> algebraic_circle(std::span<const PlanePoint> points) {
    Eigen::MatrixXd design(points.size(), 3);
    Eigen::VectorXd target(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        design.row(i) << points[i].x, points[i].y, 1.0;
        target(i) = -(points[i].x * points[i].x + points[i].y * points[i].y);
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> solver(design);
    if (solver.rank() < 3) return std::nullopt;
    const Eigen::Vector3d solution = solver.solve(target);
    const double centre_x = -solution(0) / 2.0;
    const double centre_y = -solution(1) / 2.0;
    const double radius_squared = centre_x * centre_x + centre_y * centre_y - solution(2);
    if (!(radius_squared > 0.0) || !std::isfinite(radius_squared)) return std::nullopt;
    return Eigen::Vector3d(centre_x, centre_y, std::sqrt(radius_squared));
}

}  // namespace

std::optional<CircleFit> fit_circle(std::span<const PlanePoint> points) {
    if (points.size() < 3) return std::nullopt;
    const auto start = algebraic_circle(points);
    if (!start) return std::nullopt;
    // Residual: the distance of each point from the circle (centre x, y; radius).
    auto distances = [&](const Eigen::Vector3d& circle, Eigen::VectorXd& r, Eigen::MatrixXd& jacobian) {
        if (!(circle(2) > 0.0)) return false;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const double dx = points[i].x - circle(0);
            const double dy = points[i].y - circle(1);
            const double distance = std::hypot(dx, dy);
            if (distance == 0.0) return false;  // a point at the centre: no direction to move it
            r(i) = distance - circle(2);
            jacobian.row(i) << -dx / distance, -dy / distance, -1.0;
        }
        return true;
    };
    const Eigen::Vector3d circle = detail::refine<3>(*start, points.size(), distances);
    double sum_of_squares = 0.0;
    for (const auto& point : points) {
        const double off = std::hypot(point.x - circle(0), point.y - circle(1)) - circle(2);
        sum_of_squares += off * off;
    }
    return CircleFit{circle(0), circle(1), circle(2), std::sqrt(sum_of_squares / points.size())};
}

}  // namespace diddy::calibration
