#include <gtest/gtest.h>
TEST(PnmPlaceholder, Builds) {
  SUCCEED();
}
