/// @file scalar_traits_test.cpp
/// @brief Tests of tide/ad/scalar_traits.hpp: the derivative order, width, seed and value of
///        every scalar of tide, and the comparisons every scalar derives from == and <=>.
#include "tide/ad/scalar_traits.hpp"

#include <gtest/gtest.h>

#include "tide/ad/pack.hpp"

namespace {

using tide::ad::derivative_order_v;
using tide::ad::DivergentLanes;
using tide::ad::Dual;
using tide::ad::Dual2;
using tide::ad::Pack4;
using tide::ad::ScalarTraits;
using tide::ad::SparsityScalar;
using tide::ad::SymDual2;
using tide::ad::Taped;

template <class T>
double value_of(const T& x) {
  return ScalarTraits<T>::value(x);
}

static_assert(derivative_order_v<double> == 0);
static_assert(derivative_order_v<float> == 0);
static_assert(derivative_order_v<Dual<double, 3>> == 1);
static_assert(derivative_order_v<Dual<Pack4, 3>> == 1,
              "first order over four lanes (the FOWT catenary's Newton steps depend on it)");
static_assert(derivative_order_v<Dual2<3>> == 2);
static_assert(derivative_order_v<SymDual2<3>> == 2);
static_assert(derivative_order_v<Taped<3>> == 2);
static_assert(derivative_order_v<SparsityScalar<3>> == 2);
static_assert(derivative_order_v<const Dual<double, 3>&> == 1);
static_assert(ScalarTraits<SymDual2<5>>::width == 5 && ScalarTraits<Dual<Pack4, 2>>::width == 2);

TEST(ScalarTraits, SeedIsInputIWithItsValue) {
  const auto d = tide::ad::seed<Dual<double, 3>>(2.5, 1);
  EXPECT_EQ(value_of(d), 2.5);
  EXPECT_EQ(d.v[0], 0.0);
  EXPECT_EQ(d.v[1], 1.0);
  const auto n = tide::ad::seed<Dual2<2>>(1.5, 0);
  EXPECT_EQ(value_of(n), 1.5);
  EXPECT_EQ(n.v[0].a, 1.0);
  EXPECT_EQ(n.a.v[0], 1.0);
  const auto s = tide::ad::seed<SymDual2<2>>(-1.0, 1);
  EXPECT_EQ(value_of(s), -1.0);
  EXPECT_EQ(s.grad[1], 1.0);
  const auto p = tide::ad::seed<SparsityScalar<2>>(3.0, 0);
  EXPECT_TRUE(p.depends_on(0));
  EXPECT_FALSE(p.depends_on(1));
  EXPECT_EQ(tide::ad::seed<double>(4.0, 7), 4.0);
}

TEST(ScalarTraits, EveryScalarStartsAtZero) {
  EXPECT_EQ(tide::ad::value(Dual<double, 2>()), 0.0);
  const SymDual2<3> s;
  EXPECT_EQ(s.a, 0.0);
  for (double g : s.grad) EXPECT_EQ(g, 0.0);
  for (double h : s.hess) EXPECT_EQ(h, 0.0);
  EXPECT_EQ(tide::ad::value(Taped<2>()), 0.0);
  EXPECT_EQ(tide::ad::value(SparsityScalar<2>()), 0.0);
}

template <class T>
void expect_value_comparisons(const T& one, const T& two) {
  EXPECT_TRUE(one < two);
  EXPECT_TRUE(one <= two);
  EXPECT_TRUE(two > one);
  EXPECT_TRUE(two >= one);
  EXPECT_TRUE(one != two);
  EXPECT_TRUE(one == one);
  EXPECT_TRUE(one < 2.0 && 2.0 > one && one == 1 && 1 == one && 0 < one && one != 2);
  EXPECT_FALSE(one > 1.0 || 1.0 < one || two <= 1);
}

TEST(ScalarComparisons, CompareValuesInBothOrders) {
  expect_value_comparisons(Dual<double, 2>(1.0, 0), Dual<double, 2>(2.0, 1));
  expect_value_comparisons(Dual2<2>(Dual<double, 2>(1.0, 0), 0), Dual2<2>(2.0));
  expect_value_comparisons(SymDual2<2>(1.0, 0), SymDual2<2>(2.0, 1));
  expect_value_comparisons(Taped<2>(1.0), Taped<2>(2.0));
  expect_value_comparisons(SparsityScalar<2>::variable(1.0, 0), SparsityScalar<2>(2.0));
}

TEST(ScalarComparisons, PackLanesMustAgree) {
  const Dual<Pack4, 1> x(Pack4(1.0, 2.0, 3.0, 4.0), 0);
  EXPECT_TRUE(x < 5.0);
  EXPECT_TRUE(0.5 < x);
  EXPECT_TRUE(x <= 4.0);
  EXPECT_FALSE(x > 4.0);
  EXPECT_THROW(static_cast<void>(static_cast<bool>(x < 2.5)), DivergentLanes);
  EXPECT_THROW(static_cast<void>(static_cast<bool>(2.5 > x)), DivergentLanes);
  // <= holds in every lane although the lanes are ordered differently (less, equal).
  const Dual<Pack4, 1> y(Pack4(1.0, 4.0, 3.0, 4.0), 0);
  EXPECT_TRUE(y <= 4.0);
  EXPECT_TRUE(4.0 >= y);
}

}  // namespace
