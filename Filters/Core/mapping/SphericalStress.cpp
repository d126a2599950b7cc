// SPDX-License-Identifier: BSD-3-Clause
#include "mapping/SphericalStress.h"

#include "common/LineMinimum.h"
#include "common/Parallel.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace surfelkit
{
void tangentBasis(const SpherePoint& x, SpherePoint& e1, SpherePoint& e2)
{
  // The axis least aligned with x, crossed with it, never degenerates.
  const SpherePoint axis = std::abs(x.x()) < 0.6 ? SpherePoint::UnitX()
                                                 : (std::abs(x.y()) < 0.6 ? SpherePoint::UnitY() : SpherePoint::UnitZ());
  e1 = x.cross(axis).normalized();
  e2 = x.cross(e1);
}

namespace
{
// Sum of perPair(i, k, thread) over the pairs i < k, on all threads. Rows i and
// n - 1 - i together hold n - 1 pairs, so handing out such row pairs balances the
// triangle between the threads.
template <class PerPair>
double sumOverPairs(std::size_t n, PerPair&& perPair)
{
  std::vector<double> partial(hardwareThreads(), 0.0);
  parallelChunks(
    (n + 1) / 2,
    [&](std::size_t begin, std::size_t end, unsigned thread) {
      double sum = 0;
      auto row = [&](std::size_t i) {
        for (std::size_t k = i + 1; k < n; ++k)
        {
          sum += perPair(i, k, thread);
        }
      };
      for (std::size_t p = begin; p < end; ++p)
      {
        row(p);
        if (n - 1 - p != p)
        {
          row(n - 1 - p);
        }
      }
      partial[thread] += sum;
    },
    32);
  double total = 0;
  for (double p : partial)
  {
    total += p;
  }
  return total;
}

// The normalised arc between a and b with the unit tangents at a towards b and at b
// towards a (zero when undefined): one atan2 and one square root for all three.
double arcAndTangents(const SpherePoint& a, const SpherePoint& b, SpherePoint& atA, SpherePoint& atB)
{
  const double c = a.dot(b);
  const SpherePoint acrossA = b - c * a, acrossB = a - c * b; // both of length sin(theta)
  const double s = acrossA.norm();
  if (s > 1e-15)
  {
    atA = acrossA / s;
    atB = acrossB / s;
  }
  else
  {
    atA = atB = SpherePoint::Zero();
  }
  return std::atan2(s, c) / M_PI;
}

// Gauss-Newton second derivative of squareStress along the tangent directions d:
// 2 sum_{i<k} (d r_ik / dt)^2, with d r_ik / dt = -(t_ik . d_i + t_ki . d_k) / pi.
double squareStressCurvature(const std::vector<SpherePoint>& x, const std::vector<SpherePoint>& d)
{
  return 2.0 * sumOverPairs(x.size(), [&](std::size_t i, std::size_t k, unsigned) {
    SpherePoint atI, atK;
    arcAndTangents(x[i], x[k], atI, atK);
    const double rate = -(atI.dot(d[i]) + atK.dot(d[k])) / M_PI;
    return rate * rate;
  });
}
} // namespace

double squareStress(const std::vector<SpherePoint>& x, const float* delta, std::vector<SpherePoint>* gradient)
{
  const std::size_t n = x.size();
  // Each thread adds into its own gradient copy.
  std::vector<std::vector<SpherePoint>> gradients(gradient ? hardwareThreads() : 0);
  for (auto& g : gradients)
  {
    g.assign(n, SpherePoint::Zero());
  }
  const double total = sumOverPairs(n, [&](std::size_t i, std::size_t k, unsigned thread) {
    if (!gradient)
    {
      const double r = normalisedArc(x[i], x[k]) - delta[i * n + k];
      return r * r;
    }
    SpherePoint atI, atK;
    const double r = arcAndTangents(x[i], x[k], atI, atK) - delta[i * n + k];
    gradients[thread][i] -= (2.0 * r / M_PI) * atI;
    gradients[thread][k] -= (2.0 * r / M_PI) * atK;
    return r * r;
  });
  if (gradient)
  {
    gradient->assign(n, SpherePoint::Zero());
    for (const auto& g : gradients)
    {
      for (std::size_t i = 0; i < n; ++i)
      {
        (*gradient)[i] += g[i];
      }
    }
  }
  return total;
}

StressMinimisation minimiseSquareStress(
  std::vector<SpherePoint>& x, const float* delta, double tolerance, int maxIterations)
{
  StressMinimisation result;
  const std::size_t n = x.size();
  std::vector<SpherePoint> g, gOld, gTrial, d(n), trial(n);
  double f = squareStress(x, delta, &g);
  for (std::size_t i = 0; i < n; ++i)
  {
    d[i] = -g[i];
  }
  bool alongGradient = true;
  for (int it = 0; it < maxIterations; ++it)
  {
    result.Iterations = it + 1;
    auto moveTo = [&](double t) {
      for (std::size_t i = 0; i < n; ++i)
      {
        trial[i] = moveOnSphere(x[i], t * d[i]);
      }
    };
    // The step: first the minimum of the Gauss-Newton model along d (one pass, and the
    // pass at the new point yields its gradient too); when that does not lower the
    // stress, Brent's line search. A plain Brent search costs 5-10 passes over the
    // n^2 / 2 pairs per iteration, which dominates with thousands of references.
    double slope = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      slope += g[i].dot(d[i]);
    }
    const double curvature = squareStressCurvature(x, d);
    bool stepped = false;
    const double fOld = f;
    if (slope < 0 && curvature > 0)
    {
      moveTo(-slope / curvature);
      const double fTrial = squareStress(trial, delta, &gTrial);
      if (fTrial < f)
      {
        x.swap(trial);
        gOld.swap(g);
        g.swap(gTrial);
        f = fTrial;
        stepped = true;
      }
    }
    if (!stepped)
    {
      auto phi = [&](double t) {
        moveTo(t);
        return squareStress(trial, delta, nullptr);
      };
      double largest = 0;
      for (const SpherePoint& v : d)
      {
        largest = std::max(largest, v.norm());
      }
      double fNew;
      const double t = lineMinimum(phi, f, 0.05 / std::max(largest, 1e-300), fNew); // first trial: 0.05 rad
      if (t <= 0)
      {
        if (alongGradient)
        {
          result.Converged = true; // no descent left along the gradient
          break;
        }
        for (std::size_t i = 0; i < n; ++i)
        {
          d[i] = -g[i];
        }
        alongGradient = true;
        continue;
      }
      moveTo(t);
      x.swap(trial);
      gOld.swap(g);
      f = squareStress(x, delta, &g);
    }
    if (2.0 * std::abs(fOld - f) <= tolerance * (std::abs(fOld) + std::abs(f)) + 1e-300)
    {
      result.Converged = true;
      break;
    }
    // Old gradient and direction carried to the new tangent planes by projection.
    double numerator = 0, denominator = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      gOld[i] -= gOld[i].dot(x[i]) * x[i];
      d[i] -= d[i].dot(x[i]) * x[i];
      numerator += g[i].dot(g[i] - gOld[i]);
      denominator += gOld[i].squaredNorm();
    }
    const double beta = denominator > 0 ? std::max(0.0, numerator / denominator) : 0.0;
    double descent = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      d[i] = -g[i] + beta * d[i];
      descent += d[i].dot(g[i]);
    }
    alongGradient = beta == 0.0;
    if (descent >= 0)
    {
      for (std::size_t i = 0; i < n; ++i)
      {
        d[i] = -g[i];
      }
      alongGradient = true;
    }
  }
  result.Stress = f;
  return result;
}
} // namespace surfelkit
