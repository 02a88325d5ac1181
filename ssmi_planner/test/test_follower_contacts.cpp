// FollowerContacts: stall contacts stay, stand-off obstacles are forgotten after their
// lifetime unless seen again, and the newest `capacity` points are kept.
#include "ssmi_planner/follower_contacts.h"

#include <gtest/gtest.h>

namespace roam {
namespace {

TEST(FollowerContacts, TemporaryPointsAreForgottenAfterTheirLifetime) {
  FollowerContacts contacts;
  contacts.addPermanent({1.0, 0.0});
  EXPECT_TRUE(contacts.addTemporary({0.3, -0.1}, 10.0, 20.0));
  EXPECT_EQ(contacts.size(), 2u);
  EXPECT_FALSE(contacts.expire(29.9));
  EXPECT_EQ(contacts.size(), 2u);
  EXPECT_TRUE(contacts.expire(30.0));
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts.points()[0], Eigen::Vector2d(1.0, 0.0)) << "a stall contact is never forgotten";
  EXPECT_FALSE(contacts.expire(1e9));
  EXPECT_EQ(contacts.size(), 1u);
}

TEST(FollowerContacts, AddingAgainRenewsATemporaryPointAndDoesNotRepeatIt) {
  FollowerContacts contacts;
  EXPECT_TRUE(contacts.addTemporary({0.3, -0.1}, 0.0, 20.0));
  EXPECT_FALSE(contacts.addTemporary({0.3, -0.1}, 15.0, 20.0)) << "known";
  EXPECT_EQ(contacts.size(), 1u);
  EXPECT_FALSE(contacts.expire(30.0)) << "renewed until 35 s";
  EXPECT_TRUE(contacts.expire(35.0));
  EXPECT_TRUE(contacts.empty());
}

TEST(FollowerContacts, AStallAtAStandOffPointMakesItPermanent) {
  FollowerContacts contacts;
  contacts.addTemporary({2.0, 2.0}, 0.0, 5.0);
  contacts.addPermanent({2.0, 2.0});
  EXPECT_EQ(contacts.size(), 1u);
  EXPECT_FALSE(contacts.expire(100.0));
  // ... and a stand-off there afterwards does not make it temporary again.
  contacts.addTemporary({2.0, 2.0}, 100.0, 5.0);
  EXPECT_FALSE(contacts.expire(200.0));
  EXPECT_EQ(contacts.size(), 1u);
}

TEST(FollowerContacts, KeepsTheNewestPointsUpToItsCapacity) {
  FollowerContacts contacts(3);
  for (int i = 0; i < 5; ++i) contacts.addPermanent({static_cast<double>(i), 0.0});
  ASSERT_EQ(contacts.size(), 3u);
  EXPECT_EQ(contacts.points().front(), Eigen::Vector2d(2.0, 0.0));
  EXPECT_EQ(contacts.points().back(), Eigen::Vector2d(4.0, 0.0));
  FollowerContacts none(0);
  none.addPermanent({0.0, 0.0});
  EXPECT_TRUE(none.empty());
}

}  // namespace
}  // namespace roam
