#include "Polynomial.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scanshade
{
namespace accuracy
{

double EvaluatePolynomial(const double* c, int degree, double x)
{
  double value = c[degree];
  for (int k = degree - 1; k >= 0; --k)
  {
    value = value * x + c[k];
  }
  return value;
}

double PolynomialMagnitude(const double* c, int degree, double x)
{
  const double ax = std::abs(x);
  double value = std::abs(c[degree]);
  for (int k = degree - 1; k >= 0; --k)
  {
    value = value * ax + std::abs(c[k]);
  }
  return value;
}

namespace
{

// The one root of a polynomial monotone on [a, b] whose ends have opposite signs (or one zero).
double RefineBracketedRoot(const double* c, int degree, double a, double b, double fa)
{
  double derivative[4];
  for (int k = 1; k <= degree; ++k)
  {
    derivative[k - 1] = k * c[k];
  }
  double x = 0.5 * (a + b);
  for (int iteration = 0; iteration < 200; ++iteration)
  {
    const double fx = EvaluatePolynomial(c, degree, x);
    if (fx == 0.0)
    {
      return x;
    }
    // Keep the bracket: the root stays between a and b.
    if ((fx < 0.0) == (fa < 0.0))
    {
      a = x;
      fa = fx;
    }
    else
    {
      b = x;
    }
    const double slope = EvaluatePolynomial(derivative, degree - 1, x);
    double next = slope != 0.0 ? x - fx / slope : 0.5 * (a + b);
    if (!(next > std::min(a, b) && next < std::max(a, b)))
    {
      next = 0.5 * (a + b); // Newton left the bracket: bisect instead
    }
    if (next == x ||
      std::abs(b - a) <= 4.0 * std::numeric_limits<double>::epsilon() *
          std::max(1.0, std::max(std::abs(a), std::abs(b))))
    {
      return next;
    }
    x = next;
  }
  return x;
}

} // namespace

int RealRootsInInterval(const double* c, int degree, double low, double high, double* roots)
{
  // Drop vanishing leading coefficients (relative to the others) so the recursion sees the true
  // degree.
  double scale = 0.0;
  for (int k = 0; k <= degree; ++k)
  {
    scale = std::max(scale, std::abs(c[k]));
  }
  if (!(scale > 0.0) || !(low <= high))
  {
    return 0;
  }
  while (degree > 0 && std::abs(c[degree]) <= 1e-14 * scale)
  {
    --degree;
  }
  if (degree == 0)
  {
    return 0;
  }
  if (degree == 1)
  {
    const double x = -c[0] / c[1];
    if (x >= low && x <= high)
    {
      roots[0] = x;
      return 1;
    }
    return 0;
  }
  // Critical points split [low, high] into monotone pieces.
  double derivative[4];
  for (int k = 1; k <= degree; ++k)
  {
    derivative[k - 1] = k * c[k];
  }
  double critical[4];
  const int criticalCount = RealRootsInInterval(derivative, degree - 1, low, high, critical);
  double ends[6];
  int endCount = 0;
  ends[endCount++] = low;
  for (int k = 0; k < criticalCount; ++k)
  {
    if (critical[k] > ends[endCount - 1])
    {
      ends[endCount++] = critical[k];
    }
  }
  if (high > ends[endCount - 1])
  {
    ends[endCount++] = high;
  }

  const double eps = std::numeric_limits<double>::epsilon();
  int count = 0;
  auto add = [&](double x)
  {
    // A root found from both sides of a piece boundary is one root.
    if (count > 0 && std::abs(x - roots[count - 1]) <= 64.0 * eps * std::max(1.0, std::abs(x)))
    {
      return;
    }
    roots[count++] = x;
  };
  auto isZero = [&](double x)
  {
    return std::abs(EvaluatePolynomial(c, degree, x)) <=
      16.0 * eps * PolynomialMagnitude(c, degree, x);
  };
  for (int piece = 0; piece + 1 < endCount; ++piece)
  {
    const double a = ends[piece];
    const double b = ends[piece + 1];
    const double fa = EvaluatePolynomial(c, degree, a);
    const double fb = EvaluatePolynomial(c, degree, b);
    if (isZero(a))
    {
      add(a); // a root at the interval's start or a double root at a critical point
    }
    if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0))
    {
      const double x = RefineBracketedRoot(c, degree, a, b, fa);
      if (!(count > 0 && x <= roots[count - 1]))
      {
        add(x);
      }
    }
  }
  if (isZero(ends[endCount - 1]))
  {
    add(ends[endCount - 1]);
  }
  return count;
}

} // namespace accuracy
} // namespace scanshade
