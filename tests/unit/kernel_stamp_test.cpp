// The stamp that keeps a reader (stress servo, guards, force gather) from taking a
// contact-kernel product formed for another step or another pair store.
#include <gtest/gtest.h>

#include "core/kernel_stamp.hpp"

namespace hydem {

TEST(KernelStamp, IsForItsStepAndStoreOnly) {
  KernelStamp s;
  EXPECT_FALSE(s.is_for(0, 0)) << "a fresh stamp is for no step";
  s.set(41, 700);
  EXPECT_TRUE(s.is_for(41, 700));
  EXPECT_FALSE(s.is_for(42, 700)) << "the next step";
  EXPECT_FALSE(s.is_for(40, 700)) << "the step before";
  EXPECT_FALSE(s.is_for(41, 699)) << "a store rebuilt since";
  s.clear();
  EXPECT_FALSE(s.is_for(41, 700)) << "a cleared stamp is for no step";
}

}  // namespace hydem
