// Real roots of a polynomial of degree <= 4 inside an interval, found by isolation rather than by
// a closed formula: the roots of the derivative (found the same way, recursively) split the
// interval into pieces on which the polynomial is monotone; each piece with a sign change holds
// exactly one simple root, found by Newton steps safeguarded by bisection to full double
// precision. A critical point where the polynomial is zero to rounding (a double root: a ray
// grazing a surface) is reported as a root too.
//
// Why not Ferrari's formula: it subtracts nearly equal quantities when roots cluster (a ray
// grazing a torus, the two hits on a thin tube), which loses half the digits or flips a real
// pair to complex. Isolation never decides "real or complex" by a discriminant, only by the sign
// of the polynomial itself at two points, which it evaluates with Horner's rule.
#pragma once

namespace scanshade
{
namespace accuracy
{

/// Roots of c[0] + c[1] x + ... + c[degree] x^degree in [low, high], ascending, written to
/// roots (room for degree values). Returns how many. degree <= 4; c[degree] may be zero.
int RealRootsInInterval(const double* c, int degree, double low, double high, double* roots);

/// Horner evaluation, and a bound on its rounding error's scale (sum |c_k| |x|^k).
double EvaluatePolynomial(const double* c, int degree, double x);
double PolynomialMagnitude(const double* c, int degree, double x);

} // namespace accuracy
} // namespace scanshade
