// Maximisation (Sense::maximize): the objective and the multipliers come back in the user's
// sense. Maximise x(1) of x'' = u, |u| <= u_max from rest: u = u_max, J* = u_max / 2, and
// dJ*/du_max = 1/2 = -(sum of the upper-bound multipliers of the controls) by the envelope
// theorem; the twin that minimises -x(1) has the same point and negated multipliers.
#include <gtest/gtest.h>

#include "tide/tide.hpp"

namespace {

using tide::Method;
using tide::Mesh;
using tide::Vec;

template <tide::ocp::Sense S, bool Scaled>
struct FarthestPush {
  static constexpr int nx = 2, nu = 1;
  static constexpr bool fixed_horizon = true;
  static constexpr tide::ocp::Sense sense = S;
  static constexpr double sign = S == tide::ocp::Sense::maximize ? 1.0 : -1.0;
  template <class T>
  void dynamics(const Vec<T, 2>& x, const Vec<T, 1>& u, const Vec<T, 0>&, const T&, Vec<T, 2>& xdot) const {
    xdot(0) = x(1);
    xdot(1) = u(0);
  }
  template <class T>
  T terminal_cost(const Vec<T, 2>&, const Vec<T, 2>& xf, const T&, const T&, const Vec<T, 0>&) const {
    return sign * xf(0);
  }
  tide::ocp::Bounds<FarthestPush> bounds() const {
    tide::ocp::Bounds<FarthestPush> b;
    b.fix_initial_state(Vec<double, 2>(0, 0));
    b.u_lower(0) = -2;
    b.u_upper(0) = 2;
    b.fix_times(0, 1);
    return b;
  }
  tide::ocp::Scales<FarthestPush> scales() const {
    tide::ocp::Scales<FarthestPush> s;
    if (Scaled) {
      s.x = Vec<double, 2>(10, 3);
      s.u(0) = 4;
      s.objective = 20;
    }
    return s;
  }
};

tide::ocp::Guess guess() {
  return tide::ocp::Guess::linear(tide::VectorXd::Zero(2), tide::VectorXd::Zero(2), tide::VectorXd::Zero(1),
                                  tide::VectorXd::Zero(1), 0, 1);
}

template <class P>
tide::OcpResult solved(Method m) {
  const auto r = tide::solve(P{}, m, Mesh::uniform(4, 3), guess(), tide::ipopt::Options().set("tol", 1e-12));
  EXPECT_TRUE(r.converged()) << r.nlp.message;
  return r;
}

template <bool Scaled>
void check_sense(Method m) {
  using tide::ocp::Sense;
  const auto max = solved<FarthestPush<Sense::maximize, Scaled>>(m);
  const auto min = solved<FarthestPush<Sense::minimize, Scaled>>(m);
  // J* = u_max / 2, as the user wrote it; 5e-8: Ipopt relaxes the bounds by 1e-8 relative
  // (bound_relax_factor), so u ends at 2 (1 + 1e-8).
  EXPECT_NEAR(max.objective, 1.0, 5e-8);
  EXPECT_NEAR(min.objective, -1.0, 5e-8);
  EXPECT_EQ(max.outcome(), "success");
  ASSERT_EQ(max.upper_bound_multipliers.size(), max.variables);
  ASSERT_EQ(max.constraint_multipliers.size(), max.constraints);
  // Only the controls are at an upper bound: dJ*/du_max = -(sum of the multipliers) = 1/2.
  double sum = 0;
  for (tide::Index j = 0; j < max.variables; ++j) sum += max.upper_bound_multipliers[j];
  EXPECT_NEAR(sum, -0.5, 1e-6);
  for (tide::Index r = 0; r < max.constraints; ++r)
    EXPECT_NEAR(max.constraint_multipliers[r], -min.constraint_multipliers[r], 1e-6) << "row " << r;
}

TEST(Maximisation, ObjectiveAndMultipliersInTheUsersSense) {
  for (Method m : {Method::Trapezoidal, Method::HermiteSimpson, Method::Radau}) {
    SCOPED_TRACE(tide::transcription::to_string(m));
    check_sense<false>(m);
  }
}

TEST(Maximisation, ScalesDoNotChangeTheReportedMultipliers) {
  for (Method m : {Method::Trapezoidal, Method::Radau}) {
    SCOPED_TRACE(tide::transcription::to_string(m));
    check_sense<true>(m);
    const auto plain = solved<FarthestPush<tide::ocp::Sense::maximize, false>>(m);
    const auto scaled = solved<FarthestPush<tide::ocp::Sense::maximize, true>>(m);
    for (tide::Index r = 0; r < plain.constraints; ++r)
      EXPECT_NEAR(plain.constraint_multipliers[r], scaled.constraint_multipliers[r], 1e-6) << "row " << r;
  }
}

}  // namespace
