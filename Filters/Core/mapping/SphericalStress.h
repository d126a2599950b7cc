// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The stress functionals of the spherical mapping (thesis 3.2, after Cox & Cox and Elad &
// Kimmel). Points live on the unit sphere; the distance between two of them is the
// normalised arc length theta / pi in [0, 1], compared with a normalised geodesic
// distance delta in the same range.
//
// Points move in their own tangent plane and are put back on the sphere by the
// exponential map, so no coordinate chart (and no pole of one) is involved.
#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <vector>

namespace surfelkit
{
using SpherePoint = Eigen::Vector3d;

// Normalised arc length between the unit vectors a and b. When towardB is given it gets
// the unit tangent at a pointing along the great circle to b, zero when a and b coincide
// or are antipodal (no direction is preferred there): the gradient of the normalised arc
// with respect to a move of a in its tangent plane is -towardB / pi.
inline double normalisedArc(const SpherePoint& a, const SpherePoint& b, SpherePoint* towardB = nullptr)
{
  const double c = a.dot(b);
  const SpherePoint across = b - c * a; // length sin(theta)
  const double s = across.norm();
  if (towardB)
  {
    *towardB = s > 1e-15 ? SpherePoint(across / s) : SpherePoint::Zero();
  }
  // atan2 keeps full precision near 0 and pi, where acos loses half the digits.
  return std::atan2(s, c) / M_PI;
}

// The point reached from x by moving `step` (a tangent vector at x, its length an angle
// in radians) along the great circle: the exponential map of the sphere.
inline SpherePoint moveOnSphere(const SpherePoint& x, const SpherePoint& step)
{
  const double angle = step.norm();
  if (angle < 1e-300)
  {
    return x;
  }
  return (std::cos(angle) * x + (std::sin(angle) / angle) * step).normalized();
}

// Two unit tangents (e1, e2) at the unit vector x with e1 x e2 = x.
void tangentBasis(const SpherePoint& x, SpherePoint& e1, SpherePoint& e2);

// The square stress of eq. 3.1 without its normalisation: the sum over pairs i < k of
// (arc(x_i, x_k) - delta_ik)^2, delta an n x n row-major symmetric matrix. gradient,
// when given, receives the derivative with respect to each point's tangent moves.
double squareStress(const std::vector<SpherePoint>& x, const float* delta, std::vector<SpherePoint>* gradient);

struct StressMinimisation
{
  int Iterations = 0;
  bool Converged = false;
  double Stress = 0; // the final squareStress
};

// Step 1 of the thesis: Polak-Ribiere conjugate gradients (PR+, restarted along the
// gradient when the direction stops descending) on the product of spheres, with a Brent
// line search; directions are carried to the new tangent planes by projection. Stops
// when the relative change of the stress falls below tolerance.
StressMinimisation minimiseSquareStress(
  std::vector<SpherePoint>& x, const float* delta, double tolerance, int maxIterations);

// One point against fixed anchors: f(x) = sum_m w_m (arc(x, a_m) - t_m)^2 with its
// gradient g and Gauss-Newton matrix H in the tangent basis (e1, e2) at x.
// term(m, a, t, w) fills the m-th anchor, target and weight (w = 0 skips it).
template <class Term>
double pointStress(const SpherePoint& x, std::size_t count, const Term& term, const SpherePoint& e1,
  const SpherePoint& e2, Eigen::Vector2d* g, Eigen::Matrix2d* h)
{
  double f = 0;
  Eigen::Vector2d grad = Eigen::Vector2d::Zero();
  Eigen::Matrix2d gn = Eigen::Matrix2d::Zero();
  SpherePoint a, toward;
  double t, w;
  for (std::size_t m = 0; m < count; ++m)
  {
    term(m, a, t, w);
    if (w == 0)
    {
      continue;
    }
    const double r = normalisedArc(x, a, g ? &toward : nullptr) - t;
    f += w * r * r;
    if (g)
    {
      // d r / d(tangent move) = -toward / pi
      const Eigen::Vector2d j(-toward.dot(e1) / M_PI, -toward.dot(e2) / M_PI);
      grad += 2.0 * w * r * j;
      gn += 2.0 * w * j * j.transpose();
    }
  }
  if (g)
  {
    *g = grad;
    *h = gn;
  }
  return f;
}

// atan2(s, c) for s >= 0 (the angle of a point at height s above the axis c) without
// the library call, whose argument checks cost as much as the rest of a stress term:
// the ratio of the smaller to the larger of s and |c| goes through atan(t) = t p(t^2),
// p interpolating atan(sqrt z) / sqrt z at 14 Chebyshev nodes of z in [0, 1]; measured
// error under 1e-12 rad over [0, 1] (0.3e-12 in normalised arc, far under the float
// distances). Branch-free, so a loop of them vectorises.
inline double arcAngle(double s, double c)
{
  const double ac = std::abs(c);
  const double small = std::min(s, ac), large = std::max(s, ac);
  const double t = large > 0 ? small / large : 0.0;
  const double z = t * t;
  double p = -0.00026658909129244937;
  for (double k : { 0.0021627093665301795, -0.0082416493927926875, 0.019937008906189085, -0.035267229958533007,
         0.050455197015513216, -0.063660716403579232, 0.07614242425224152, -0.090767968723083306,
         0.11109428026403885, -0.14285592359757754, 0.19999995338500684, -0.33333333262435011,
         0.99999999999819378 })
  {
    p = p * z + k;
  }
  double angle = t * p;
  angle = s > ac ? 0.5 * M_PI - angle : angle;
  return c < 0 ? M_PI - angle : angle;
}

// pointStress over anchors given as arrays (coordinates ax, ay, az, targets t, weights
// w), in the dot-product form: with the tangent basis (e1, e2) at x, an anchor a has
// cos = x . a and the tangent part (a . e1, a . e2) of length sin, whose direction is the
// gradient's, so a term costs three dot products, one square root and arcAngle instead of
// a tangent vector, its normalisation and atan2. The same f, g and H as pointStress up
// to rounding (not bit for bit: the Bijective mode uses it, steps 3-6 keep pointStress).
inline double pointStressPacked(const SpherePoint& x, const SpherePoint& e1, const SpherePoint& e2,
  std::size_t count, const double* ax, const double* ay, const double* az, const double* t, const double* w,
  Eigen::Vector2d& g, Eigen::Matrix2d& h)
{
  double f = 0, g0 = 0, g1 = 0, h00 = 0, h01 = 0, h11 = 0;
  for (std::size_t m = 0; m < count; ++m)
  {
    const double c = x.x() * ax[m] + x.y() * ay[m] + x.z() * az[m];
    const double u = e1.x() * ax[m] + e1.y() * ay[m] + e1.z() * az[m];
    const double v = e2.x() * ax[m] + e2.y() * ay[m] + e2.z() * az[m];
    const double sine = std::sqrt(u * u + v * v);
    const double r = arcAngle(sine, c) * (1.0 / M_PI) - t[m];
    // d r / d(tangent move) = -(u, v) / (pi sin), zero where the direction is undefined.
    const double scale = sine > 1e-15 ? -1.0 / (M_PI * sine) : 0.0;
    const double ju = u * scale, jv = v * scale;
    const double wr = w[m] * r;
    f += wr * r;
    g0 += wr * ju;
    g1 += wr * jv;
    h00 += w[m] * ju * ju;
    h01 += w[m] * ju * jv;
    h11 += w[m] * jv * jv;
  }
  g = Eigen::Vector2d(2 * g0, 2 * g1);
  h << 2 * h00, 2 * h01, 2 * h01, 2 * h11;
  return f;
}

// Minimises pointStress over the unit vector x by Levenberg-Marquardt (Gauss-Newton
// steps in the tangent plane, damped until they decrease f); returns the final f.
// This is how steps 3-5 move the surfels: with the other points held, each point's
// share of the rectangular stress is an independent 2-D least-squares problem over a
// few hundred terms, which Gauss-Newton solves to full precision in a handful of
// steps. A global conjugate-gradient run would instead pay a full n x N stress
// evaluation per line-search trial, and converge slowly: the reference points carry N
// terms each and the others only n, so its Hessian is scaled unevenly by N / n.
template <class Term>
double fitPoint(SpherePoint& x, std::size_t count, const Term& term, int maxIterations = 30)
{
  SpherePoint e1, e2;
  tangentBasis(x, e1, e2);
  Eigen::Vector2d g, gTrial;
  Eigen::Matrix2d h, hTrial;
  double f = pointStress(x, count, term, e1, e2, &g, &h);
  double damping = 1e-3 * (h.trace() + 1e-12);
  for (int it = 0; it < maxIterations; ++it)
  {
    bool improved = false;
    for (int attempt = 0; attempt < 12 && !improved; ++attempt)
    {
      const Eigen::Matrix2d damped = h + damping * Eigen::Matrix2d::Identity(); // SPD
      const Eigen::Vector2d s = -(damped.inverse() * g);
      // 1e-5 rad is under 1 % of the surfel spacing on the sphere up to a few million
      // surfels: a smaller step would not show, so a point already there costs one pass.
      const double stepLength = s.norm();
      if (!(stepLength > 1e-5))
      {
        return f;
      }
      // The trial is evaluated with its gradient: accepted trials (most of them) then
      // cost one pass over the terms instead of two.
      const SpherePoint trial = moveOnSphere(x, s[0] * e1 + s[1] * e2);
      SpherePoint t1, t2;
      tangentBasis(trial, t1, t2);
      const double fTrial = pointStress(trial, count, term, t1, t2, &gTrial, &hTrial);
      if (fTrial < f)
      {
        const double decrease = f - fTrial;
        x = trial;
        e1 = t1;
        e2 = t2;
        f = fTrial;
        g = gTrial;
        h = hTrial;
        damping = std::max(damping / 3.0, 1e-9 * (h.trace() + 1e-12));
        improved = true;
        if (decrease <= 1e-9 * f)
        {
          return f;
        }
      }
      else
      {
        damping = 4.0 * damping + 1e-12;
      }
    }
    if (!improved)
    {
      return f;
    }
  }
  return f;
}
} // namespace surfelkit
