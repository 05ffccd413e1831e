#pragma once
// Non-negative least squares with weights summing to one, on the normal equations:
// minimise 1/2 w^T G w - h^T w subject to w >= 0 and sum w = 1, by a primal active-set method
// (Lawson and Hanson's, with the sum as an equality constraint). G is m x m symmetric positive
// definite, row-major; m is small (a vertex's candidate joints).
#include <span>
#include <vector>

namespace handrig {

/// The minimiser: m weights, each >= 0, summing to 1 (to rounding). Throws std::invalid_argument
/// for m == 0 or a G of the wrong size.
std::vector<double> simplex_least_squares(std::span<const double> G, std::span<const double> h);

}  // namespace handrig
