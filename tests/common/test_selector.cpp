// Selection by name: an unknown name must list every valid one, sorted.
#include "common/selector.hpp"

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
