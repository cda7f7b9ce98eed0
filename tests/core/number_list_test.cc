#include "clever/core/number_list.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clever/core/error.h"

namespace clever {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(ParseNumberList, ReadsExactlyTheNumbersGiven) {
  EXPECT_THAT(ParseNumberList("0.5,-2,1e-3", 3, "--x", ""), ElementsAre(0.5, -2.0, 1e-3));
}

TEST(ParseNumberList, AWrongCountNamesTheOptionTheTextAndTheCount) {
  EXPECT_THAT([] { (void)ParseNumberList("1,2", 3, "--x", " (expected a,b,c)"); },
              ThrowsMessage<InputError>(HasSubstr("--x '1,2' has 2 numbers (expected a,b,c)")));
}

TEST(ParseNumberList, EmptyItemsWordsAndNonFiniteValuesAreNotNumbers) {
  for (const char* text : {"1,,2", "1,a,2", "1,nan,2", "1,inf,2", "1,2,"}) {
    EXPECT_THAT([text] { (void)ParseNumberList(text, 3, "--x", ""); },
                ThrowsMessage<InputError>(HasSubstr("is not a number")))
        << text;
  }
}

}  // namespace
}  // namespace clever
