// Bad input throws a tide::Error subclass whose message names the item and the value.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "examples/classic/problems.hpp"
#include "support/test_problems.hpp"

namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using tide::Method;
using tide::Mesh;

template <class E, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("wrong exception type: ") + e.what();
  }
  return "no exception";
}

struct InvertedBounds : classic::BrysonDenham {
  tide::ocp::Bounds<classic::BrysonDenham> bounds() const {
    auto b = classic::BrysonDenham::bounds();
    b.u_lower(0) = 3;
    b.u_upper(0) = -2;
    return b;
  }
};

TEST(Validation, LowerBoundAboveUpperBoundNamesTheVariableAndValues) {
  const InvertedBounds p;
  const auto msg = message_of<tide::BoundsError>(
      [&] { tide::nlp::TranscribedNlp<InvertedBounds>(p, Method::Trapezoidal, Mesh::uniform(4), p.guess()); });
  EXPECT_THAT(msg, AllOf(HasSubstr("control u[0]"), HasSubstr("3"), HasSubstr("-2")));
}

struct NanDynamics : classic::LinearQuadratic {
  template <class T>
  void dynamics(const tide::Vec<T, 1>& x, const tide::Vec<T, 1>& u, const tide::Vec<T, 0>&,
                const T& t, tide::Vec<T, 1>& xdot) const {
    using std::log;
    // log of a negative number once t > 1: NaN at the later nodes of the guess.
    xdot(0) = u(0) + x(0) * log(1.0 - 0.9 * t);
  }
};

TEST(Validation, NonFiniteDynamicsAtTheGuessNamesFunctionNodeAndComponent) {
  const NanDynamics p;
  const auto msg = message_of<tide::NonFiniteError>(
      [&] { tide::nlp::TranscribedNlp<NanDynamics>(p, Method::Trapezoidal, Mesh::uniform(4), p.guess()); });
  EXPECT_THAT(msg, AllOf(HasSubstr("dynamics"), HasSubstr("component 0"), HasSubstr("node 3"),
                         HasSubstr("nan")));
}

TEST(Validation, GuessOfTheWrongSize) {
  const classic::BrysonDenham p;
  auto guess = tide::ocp::Guess::linear(Eigen::Vector3d(0, 1, 2), Eigen::Vector3d(0, -1, 2),
                                        tide::VectorXd::Zero(1), tide::VectorXd::Zero(1), 0, 1);
  const auto msg = message_of<tide::SizeError>(
      [&] { tide::nlp::TranscribedNlp<classic::BrysonDenham>(p, Method::Radau, Mesh::uniform(2), guess); });
  EXPECT_THAT(msg, AllOf(HasSubstr("3 entries"), HasSubstr("nx = 2")));
  const auto msg2 = message_of<tide::SizeError>([] {
    tide::ocp::Guess::linear(Eigen::Vector2d(0, 1), Eigen::Vector3d(0, 1, 2), tide::VectorXd::Zero(1),
                             tide::VectorXd::Zero(1), 0, 1);
  });
  EXPECT_THAT(msg2, AllOf(HasSubstr("2 entries"), HasSubstr("3")));
}

TEST(Validation, ParameterGuessOfTheWrongSize) {
  const tide::testing::KitchenSink p;
  auto guess = p.guess();
  guess.p = tide::VectorXd::Zero(3);
  const auto msg = message_of<tide::SizeError>([&] {
    tide::nlp::TranscribedNlp<tide::testing::KitchenSink>(p, Method::Trapezoidal, Mesh::uniform(2), guess);
  });
  EXPECT_THAT(msg, AllOf(HasSubstr("3 entries"), HasSubstr("np = 1")));
}

TEST(Validation, BadMeshes) {
  EXPECT_THAT(message_of<tide::MeshError>([] { Mesh::uniform(0); }), HasSubstr("0"));
  EXPECT_THAT(message_of<tide::MeshError>([] { Mesh::from_fractions({0.5, 0.0, 0.5}, {3}); }),
              AllOf(HasSubstr("interval 1"), HasSubstr("fraction 0")));
  EXPECT_THAT(message_of<tide::MeshError>([] { Mesh::from_fractions({0.7, -0.2, 0.5}, {3}); }),
              AllOf(HasSubstr("interval 1"), HasSubstr("-0.2")));
  EXPECT_THAT(message_of<tide::MeshError>([] { Mesh::from_fractions({0.5, 0.5}, {3, 0}); }),
              AllOf(HasSubstr("interval 1"), HasSubstr("0 nodes")));
  EXPECT_THAT(message_of<tide::MeshError>([] { Mesh::from_fractions({0.5, 0.6}, {3}); }),
              HasSubstr("sum to 1.1"));
  EXPECT_THAT(message_of<tide::MeshError>([] { Mesh::from_breakpoints({0.0, 0.6, 0.4, 1.0}, {3}); }),
              HasSubstr("interval 1"));
}

TEST(Validation, UnknownMethodName) {
  EXPECT_THAT(message_of<tide::OptionError>([] { tide::transcription::parse_method("euler"); }),
              AllOf(HasSubstr("euler"), HasSubstr("radau")));
}

struct FreeTimeButFixedHorizon : classic::BrysonDenham {
  tide::ocp::Bounds<classic::BrysonDenham> bounds() const {
    auto b = classic::BrysonDenham::bounds();
    b.tf_upper = 2;
    return b;
  }
};

TEST(Validation, FixedHorizonPromiseBrokenByFreeTime) {
  const FreeTimeButFixedHorizon p;
  const auto msg = message_of<tide::BoundsError>([&] {
    tide::nlp::TranscribedNlp<FreeTimeButFixedHorizon>(p, Method::Trapezoidal, Mesh::uniform(2), p.guess());
  });
  EXPECT_THAT(msg, HasSubstr("fixed_horizon"));
}

struct BadScale : classic::LinearQuadratic {
  tide::ocp::Scales<classic::LinearQuadratic> scales() const {
    tide::ocp::Scales<classic::LinearQuadratic> s;
    s.x(0) = -1;
    return s;
  }
};

TEST(Validation, NonPositiveScale) {
  const BadScale p;
  const auto msg = message_of<tide::BoundsError>([&] {
    tide::nlp::TranscribedNlp<BadScale>(p, Method::Trapezoidal, Mesh::uniform(2), p.guess());
  });
  EXPECT_THAT(msg, AllOf(HasSubstr("state[0]"), HasSubstr("-1")));
}

struct NotAProblem {
  static constexpr int nx = 1, nu = 1;
};

TEST(ProblemConcept, OptionalSizesDefaultToZero) {
  static_assert(tide::ocp::np_of<classic::BrysonDenham> == 0);
  static_assert(tide::ocp::nc_of<classic::BrysonDenham> == 0);
  static_assert(tide::ocp::nt_of<classic::BrysonDenham> == 0);
  static_assert(tide::ocp::nt_of<classic::Brachistochrone> == 2);
  static_assert(tide::ocp::nc_of<tide::testing::KitchenSink> == 2);
  static_assert(tide::ocp::OcpProblem<tide::testing::KitchenSink>);
  static_assert(!tide::ocp::OcpProblem<NotAProblem>);
  SUCCEED();
}

}  // namespace

namespace {
// Uniform meshes of many intervals: K fractions 1/K would sum to 1 only within K eps.
TEST(Mesh, UniformMeshesOfManyIntervalsAreValid) {
  for (int k : {3, 7, 49999, 99999}) {
    const auto m = tide::Mesh::uniform(k, 2);
    EXPECT_EQ(m.intervals(), k);
    EXPECT_EQ(m.breakpoint(k), 1.0);
    EXPECT_NEAR(m.length(k - 1), 1.0 / k, 1e-15);
  }
}
// A uniform mesh's intervals are alike bit for bit (so are the transcription weights of its
// interior nodes), and each length matches its breakpoints up to rounding.
TEST(Mesh, UniformIntervalsHaveIdenticalLengths) {
  for (int k : {3, 7, 1000}) {
    const auto m = tide::Mesh::uniform(k, 3);
    for (int j = 0; j < k; ++j) {
      EXPECT_EQ(m.length(j), m.length(0)) << "interval " << j << " of " << k;
      EXPECT_NEAR(m.breakpoint(j + 1) - m.breakpoint(j), m.length(j), 4e-16);
    }
  }
  // Given fractions are kept as the lengths.
  const auto f = tide::Mesh::from_fractions({0.25, 0.5, 0.25}, {2});
  EXPECT_EQ(f.length(1), 0.5);
  EXPECT_THROW(tide::Mesh::uniform(4, 0), tide::MeshError);
}
}  // namespace
