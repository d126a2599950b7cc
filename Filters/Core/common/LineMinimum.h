// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One-dimensional minimisation along a search direction for the conjugate gradients
// of the accurate geodesics (wolfeStep) and of the spherical mapping (lineMinimum).
#include <algorithm>
#include <cmath>

namespace surfelkit
{
// Minimum of phi on t > 0 by Brent's method (parabolic steps, golden sections) after an
// adaptive bracketing that grows or shrinks the trial step from `step`; returns the
// step taken and phi there.
template <class Phi>
inline double lineMinimum(Phi&& phi, double phi0, double step, double& best)
{
  constexpr double golden = 1.618033988749895, cgold = 0.3819660112501051;
  double a = 0, fa = phi0;
  double b = step, fb = phi(b);
  // Shrink until the trial step decreases phi, or give up (no descent along d).
  int shrink = 0;
  while (!(fb < fa) && shrink < 30) // !(<) also shrinks away from NaN
  {
    b *= 0.25;
    fb = phi(b);
    ++shrink;
  }
  if (!(fb < fa))
  {
    best = fa;
    return 0;
  }
  double c = b * golden + b, fc = phi(c);
  for (int grow = 0; fc < fb && grow < 40; ++grow)
  {
    a = b;
    fa = fb;
    b = c;
    fb = fc;
    c = b + golden * (b - a);
    fc = phi(c);
  }
  // Brent on [a, c] with b inside, phi(b) < phi(a), phi(c).
  double x = b, w = b, v = b, fx = fb, fw = fb, fv = fb;
  double lo = a, hi = c, d = 0, e = 0;
  for (int it = 0; it < 40; ++it)
  {
    const double mid = 0.5 * (lo + hi);
    const double tol = 1e-2 * std::abs(x) + 1e-12;
    if (std::abs(x - mid) <= 2 * tol - 0.5 * (hi - lo))
    {
      break;
    }
    bool golden_step = true;
    if (std::abs(e) > tol)
    {
      const double r = (x - w) * (fx - fv), q0 = (x - v) * (fx - fw);
      double pp = (x - v) * q0 - (x - w) * r, q = 2 * (q0 - r);
      if (q > 0)
      {
        pp = -pp;
      }
      q = std::abs(q);
      if (std::abs(pp) < std::abs(0.5 * q * e) && pp > q * (lo - x) && pp < q * (hi - x))
      {
        e = d;
        d = pp / q;
        golden_step = false;
      }
    }
    if (golden_step)
    {
      e = x >= mid ? lo - x : hi - x;
      d = cgold * e;
    }
    const double u = std::abs(d) >= tol ? x + d : x + (d > 0 ? tol : -tol);
    const double fu = phi(u);
    if (fu <= fx)
    {
      (u >= x ? lo : hi) = x;
      v = w;
      fv = fw;
      w = x;
      fw = fx;
      x = u;
      fx = fu;
    }
    else
    {
      (u < x ? lo : hi) = u;
      if (fu <= fw || w == x)
      {
        v = w;
        fv = fw;
        w = u;
        fw = fu;
      }
      else if (fu <= fv || v == x || v == w)
      {
        v = u;
        fv = fu;
      }
    }
  }
  best = fx;
  return x;
}

// A step along a descent direction that meets the strong Wolfe conditions
//   phi(t) <= phi(0) + c1 t phi'(0),  |phi'(t)| <= c2 |phi'(0)|
// (Nocedal and Wright, Numerical Optimization, algorithms 3.5 and 3.6: grow the step
// until the minimum is bracketed, then narrow the bracket by safeguarded cubic
// interpolation of the values and slopes at its ends). For objectives whose slope costs
// no more than their value: phi(t, slope) returns phi(t) and sets slope = phi'(t). Where
// the gradient comes with every evaluation this needs about 3 evaluations per step
// against Brent's dozen (lineMinimum; measured in the geodesics' conjugate gradients),
// and c2 = 0.1 keeps the steps exact enough for nonlinear conjugate gradients. Returns
// the step and phi there in `best`; 0 when no step was found to decrease phi enough:
// slope0 not negative, or 30 narrowings without one (in practice the decrease is lost
// in rounding, near the minimum), which the caller takes for convergence as it did
// Brent's step 0. Once a decreasing step is bracketed within 1 % (Brent's tolerance
// here), its best end is taken even if the slope there is not flat enough: slopes from
// a projection solved to a tolerance (the MLS surface) are too noisy for the curvature
// condition, and narrowing on took the MLS model's paths 2-3x the evaluations.
template <class Phi>
inline double wolfeStep(Phi&& phi, double phi0, double slope0, double step, double& best, double c1 = 1e-4,
  double c2 = 0.1)
{
  best = phi0;
  if (!(slope0 < 0) || !(step > 0))
  {
    return 0;
  }
  auto decreases = [&](double t, double f) { return f <= phi0 + c1 * t * slope0; }; // false for NaN
  auto flat = [&](double slope) { return std::abs(slope) <= -c2 * slope0; };
  // The bracket: lo satisfies sufficient decrease and has the lowest value seen; the
  // minimum lies between lo and hi (either side of it).
  double lo = 0, fLo = phi0, sLo = slope0, hi = 0, fHi = 0, sHi = 0;
  bool bracketed = false;
  double t = step;
  for (int grow = 0; grow < 30 && !bracketed; ++grow)
  {
    double s;
    const double f = phi(t, s);
    if (!decreases(t, f) || (grow > 0 && f >= fLo))
    {
      hi = t, fHi = f, sHi = s;
      bracketed = true;
    }
    else if (flat(s))
    {
      best = f;
      return t;
    }
    else if (s >= 0)
    {
      hi = lo, fHi = fLo, sHi = sLo;
      lo = t, fLo = f, sLo = s;
      bracketed = true;
    }
    else
    {
      lo = t, fLo = f, sLo = s;
      t *= 4;
    }
  }
  for (int narrow = 0; bracketed && narrow < 30; ++narrow)
  {
    const double width = std::abs(hi - lo);
    if (width <= 1e-12 * std::max(lo, hi) || (lo > 0 && width <= 1e-2 * lo))
    {
      break;
    }
    // Cubic through (lo, fLo, sLo) and (hi, fHi, sHi); bisection where it has no
    // minimum or the far end is not finite. Kept 10 % of the width from both ends.
    t = 0.5 * (lo + hi);
    if (std::isfinite(fHi) && std::isfinite(sHi))
    {
      const double d1 = sLo + sHi - 3 * (fLo - fHi) / (lo - hi);
      const double root = d1 * d1 - sLo * sHi;
      if (root >= 0)
      {
        const double d2 = std::copysign(std::sqrt(root), hi - lo);
        const double denominator = sHi - sLo + 2 * d2;
        if (denominator != 0)
        {
          t = hi - (hi - lo) * (sHi + d2 - d1) / denominator;
        }
      }
    }
    const double a = std::min(lo, hi) + 0.1 * width, b = std::max(lo, hi) - 0.1 * width;
    t = std::isfinite(t) ? std::clamp(t, a, b) : 0.5 * (lo + hi);
    double s;
    const double f = phi(t, s);
    if (!decreases(t, f) || f >= fLo)
    {
      hi = t, fHi = f, sHi = s;
    }
    else
    {
      if (flat(s))
      {
        best = f;
        return t;
      }
      if (s * (hi - lo) >= 0)
      {
        hi = lo, fHi = fLo, sHi = sLo;
      }
      lo = t, fLo = f, sLo = s;
    }
  }
  best = fLo;
  return lo;
}
} // namespace surfelkit
