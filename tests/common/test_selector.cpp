// Selection by name: an unknown name must list every valid one, sorted.
#include "thermalDEM/common/selector.hpp"

#include <gtest/gtest.h>

using thermalDEM::InputError;
using thermalDEM::Selector;

TEST(Selector, findsKnownName)
{
    Selector<int> s("dragModel", {{"BrownLawler", 1}, {"DiFelice", 2}});
    EXPECT_EQ(s.select("DiFelice"), 2);
}

TEST(Selector, unknownNameListsValidOnes)
{
    Selector<int> s("dragModel", {{"WenYu", 3}, {"BrownLawler", 1}, {"DiFelice", 2}});
    try
    {
        s.select("brownLawler");
        FAIL() << "unknown name accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.keyword(), "dragModel");
        EXPECT_EQ(e.value(), "brownLawler");
        EXPECT_EQ(e.valid(), "one of (BrownLawler DiFelice WenYu)");
    }
}

namespace {
struct ToyCoeffs
{
    double a = 2.5;                                 // [m]
    double b = thermalDEM::requiredCoefficient;     // [-]
};
const std::vector<thermalDEM::CoefficientField<ToyCoeffs>> toyFields{
    {"a", &ToyCoeffs::a, "m"}, {"b", &ToyCoeffs::b, "-"}};

Selector<int> toys()
{
    return Selector<int>::withCoefficients(
        "toyModel", {{"Toy", {1, thermalDEM::describe(toyFields)}}, {"Plain", {2, {}}}});
}
}

TEST(Selector, coefficientsAreDescribedWithTheirDefaults)
{
    const auto s = toys();
    const auto& c = s.coefficients("Toy");
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c[0].name, "a");
    EXPECT_EQ(c[0].defaultValue, 2.5);
    EXPECT_EQ(c[0].unit, "m");
    EXPECT_FALSE(c[0].required());
    EXPECT_TRUE(c[1].required());
    EXPECT_TRUE(s.coefficients("Plain").empty());
    EXPECT_THROW(s.coefficients("Nobody"), InputError);
}

TEST(Selector, readFillsDefaultsAndAssignsTheStruct)
{
    const auto s = toys();
    const thermalDEM::CoefficientValues v = s.read("Toy", {{"b", 7}});
    EXPECT_EQ(v.at("a"), 2.5);
    EXPECT_EQ(v.at("b"), 7);
    const ToyCoeffs t = thermalDEM::assign(toyFields, v);
    EXPECT_EQ(t.a, 2.5);
    EXPECT_EQ(t.b, 7);
}

TEST(Selector, readRejectsUnknownAndMissingCoefficients)
{
    const auto s = toys();
    try
    {
        s.read("Toy", {{"b", 1}, {"c", 3}});
        FAIL() << "unknown coefficient accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.where(), "ToyCoeffs");
        EXPECT_EQ(e.keyword(), "c");
        EXPECT_EQ(e.valid(), "a coefficient of Toy, one of (a b)");
    }
    EXPECT_THROW(s.read("Toy", {{"a", 1}}), InputError);        // b is required
    EXPECT_THROW(s.read("Plain", {{"a", 1}}), InputError);      // Plain has none
    EXPECT_TRUE(s.read("Plain", {}).empty());
}
