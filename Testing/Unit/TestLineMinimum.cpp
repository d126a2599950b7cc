// SPDX-License-Identifier: BSD-3-Clause
#include "common/LineMinimum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

using namespace surfelkit;

namespace
{
// A one-dimensional function with its derivative, counting evaluations.
struct Counted
{
  std::function<double(double)> F, Slope;
  int Evaluations = 0;
  double operator()(double t, double& slope)
  {
    ++Evaluations;
    slope = Slope(t);
    return F(t);
  }
};

// The two strong Wolfe conditions wolfeStep promises, with its default c1 and c2.
void expectWolfe(Counted& phi, double t, double best)
{
  const double f0 = phi.F(0), s0 = phi.Slope(0);
  ASSERT_GT(t, 0);
  EXPECT_EQ(best, phi.F(t));
  EXPECT_LE(phi.F(t), f0 + 1e-4 * t * s0);
  EXPECT_LE(std::abs(phi.Slope(t)), 0.1 * std::abs(s0));
}
} // namespace

TEST(WolfeStep, MeetsBothConditionsFromAnyFirstStep)
{
  // A quadratic with its minimum at 3, and -t e^(-t) with its minimum at 1 (it flattens
  // out beyond, so that too long a step lands where the slope is small but the value high).
  Counted quadratic{ [](double t) { return (t - 3) * (t - 3); }, [](double t) { return 2 * (t - 3); } };
  Counted bump{ [](double t) { return -t * std::exp(-t); }, [](double t) { return (t - 1) * std::exp(-t); } };
  for (Counted* phi : { &quadratic, &bump })
  {
    for (double first : { 1e-6, 0.1, 1.0, 2.0, 50.0 })
    {
      double slope0;
      const double f0 = (*phi)(0, slope0);
      double best = 0;
      const double t = wolfeStep(*phi, f0, slope0, first, best);
      SCOPED_TRACE(first);
      expectWolfe(*phi, t, best);
    }
  }
}

TEST(WolfeStep, TakesAGoodFirstStepAtOnce)
{
  Counted quadratic{ [](double t) { return (t - 3) * (t - 3); }, [](double t) { return 2 * (t - 3); } };
  double best = 0;
  EXPECT_EQ(wolfeStep(quadratic, 9.0, -6.0, 3.0, best), 3.0);
  EXPECT_EQ(best, 0.0);
  EXPECT_EQ(quadratic.Evaluations, 1);
}

TEST(WolfeStep, RefusesADirectionThatDoesNotDescend)
{
  Counted quadratic{ [](double t) { return (t + 1) * (t + 1); }, [](double t) { return 2 * (t + 1); } };
  double best = -1;
  EXPECT_EQ(wolfeStep(quadratic, 1.0, 2.0, 1.0, best), 0.0);
  EXPECT_EQ(best, 1.0);
  EXPECT_EQ(quadratic.Evaluations, 0);
  // Rounding only: phi is flat to its last bits along a direction its slope calls descending.
  Counted flat{ [](double) { return 1.0; }, [](double) { return -1e-3; } };
  EXPECT_EQ(wolfeStep(flat, 1.0, -1e-3, 1.0, best), 0.0);
  EXPECT_EQ(best, 1.0);
}

TEST(WolfeStep, StepsBackFromWhereTheFunctionIsNotFinite)
{
  // Minimum at 1.5; beyond 2 the objective is NaN (a diverged evaluation).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Counted guarded{ [nan](double t) { return t > 2 ? nan : (t - 1.5) * (t - 1.5); },
    [nan](double t) { return t > 2 ? nan : 2 * (t - 1.5); } };
  double best = 0;
  const double t = wolfeStep(guarded, 2.25, -3.0, 10.0, best);
  expectWolfe(guarded, t, best);
  EXPECT_TRUE(std::isfinite(best));
}

TEST(WolfeStep, SettlesWithinOnePercentWhereTheSlopesAreNoisy)
{
  // A projection solved to a tolerance (the MLS surface) gives slopes off by more than
  // the curvature condition allows: the bracket is narrowed to 1 % of the step and its
  // best end taken, not narrowed 30 times (that tripled the evaluations of MLS paths).
  Counted noisy{ [](double t) { return (t - 1) * (t - 1); },
    [](double t) { return 2 * (t - 1) + 0.5 * std::cos(1e4 * t); } };
  double best = 0;
  const double t = wolfeStep(noisy, 1.0, -2.0, 0.3, best);
  EXPECT_GT(t, 0.5);
  EXPECT_LT(t, 1.5);
  EXPECT_EQ(best, noisy.F(t));
  EXPECT_LE(best, 1.0 - 1e-4 * t * 2.0);
  EXPECT_LE(noisy.Evaluations, 10); // measured 6; 20 without the 1 % stop
}
